# The CMake package of an installed ssmc: `find_package(ssmc)` gives ssmc::core, ssmc::pareto,
# ssmc::solvers, ssmc::drl (when built) and ssmc::experiments with their dependencies
# (docs/python.md, "The CMake package"). Each area installs its own library and headers into the
# export set ssmcTargets; this file installs the set, the config file and the version file.
include(CMakePackageConfigHelpers)

set(SSMC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ssmc
    CACHE PATH "Where `cmake --install` puts ssmcConfig.cmake (relative to the prefix)")

# What the config file must find again, as this build found it.
set(SSMC_PACKAGE_WITH_MPI ${SSMC_WITH_MPI})
set(SSMC_PACKAGE_WITH_DRL OFF)
if(TARGET ssmc_drl)
  set(SSMC_PACKAGE_WITH_DRL ON)
endif()
set(SSMC_PACKAGE_WITH_OPENMP ${OpenMP_CXX_FOUND})

install(EXPORT ssmcTargets NAMESPACE ssmc:: FILE ssmcTargets.cmake
        DESTINATION ${SSMC_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ssmcConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ssmcConfig.cmake
                              INSTALL_DESTINATION ${SSMC_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ssmcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ssmcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ssmcConfigVersion.cmake
        DESTINATION ${SSMC_INSTALL_CMAKEDIR})
