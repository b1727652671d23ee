# The Python module `ssmc` (docs/python.md): pybind11 bindings of the environment, the SSMCMOP, the
# solver registry, the pareto library and the result store, plus pure-Python parts (python/ssmc/).
# The build tree holds an importable package in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH=that).

# The compiled module is linked against the static libraries: they must be position independent.
set_target_properties(ssmc_core ssmc_pareto ssmc_solvers ssmc_experiments
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB ssmc_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(ssmc_python MODULE ${ssmc_python_sources})
target_include_directories(ssmc_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ssmc_python PRIVATE ssmc::core ssmc::pareto ssmc::solvers ssmc::experiments
                                          nlohmann_json::nlohmann_json fmt::fmt ssmc_warnings)
if(SSMC_WITH_MPI)
  # As for the program (experiments/CMakeLists.txt): libmpi named directly, before libdmumps_seq.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(ssmc_python PRIVATE MPI::MPI_CXX)
endif()
set(ssmc_python_package_dir ${CMAKE_CURRENT_BINARY_DIR}/ssmc)
set_target_properties(ssmc_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${ssmc_python_package_dir})

# The pure-Python files, copied beside the compiled module so the build tree is a package.
file(GLOB ssmc_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssmc/*.py)
set(ssmc_python_copies "")
foreach(source ${ssmc_python_files})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${ssmc_python_package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}
                             ${ssmc_python_package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND ssmc_python_copies ${ssmc_python_package_dir}/${name})
endforeach()
add_custom_target(ssmc_python_files ALL DEPENDS ${ssmc_python_copies})
add_dependencies(ssmc_python ssmc_python_files)

set(SSMC_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE PATH "Where `cmake --install` puts the ssmc Python package (relative to the prefix)")
install(TARGETS ssmc_python LIBRARY DESTINATION ${SSMC_PYTHON_INSTALL_DIR}/ssmc COMPONENT python)
install(FILES ${ssmc_python_files} DESTINATION ${SSMC_PYTHON_INSTALL_DIR}/ssmc COMPONENT python)
