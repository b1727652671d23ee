# ssmc_add_library(NAME SOURCES src... [PUBLIC dep...] [PRIVATE dep...] [NOT_INSTALLED])
#
# One library of the project: the target ssmc_NAME with the alias ssmc::NAME, its headers in the
# calling folder's include/, position independent (the Python module links the static libraries
# into a shared object), warnings as a private setting, and, unless NOT_INSTALLED, installed into
# the CMake package (cmake/SsmcPackage.cmake) as ssmc::NAME with its headers. The headers under a
# detail/ folder are the library's own and are not installed: no installed header may include one.
function(ssmc_add_library name)
  cmake_parse_arguments(ARG "NOT_INSTALLED" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target ssmc_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(ssmc::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} ssmc_warnings)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  if(NOT ARG_NOT_INSTALLED)
    install(TARGETS ${target} EXPORT ssmcTargets)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            PATTERN detail EXCLUDE)
  endif()
endfunction()
