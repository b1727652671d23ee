# The CMake package end to end: `cmake --install` of this build into a temporary prefix, then a
# ten-line external project (consumer/) found through find_package(ssmc) that links ssmc::core,
# steps the environment and checks a value; and the installed Python module imported.
if(TARGET ssmc)
  set(ssmc_package_python "")
  if(TARGET ssmc_python)  # the installed module is imported too
    set(ssmc_package_python ${Python3_EXECUTABLE} ${SSMC_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME package.install_and_consume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${CMAKE_COMMAND}
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_CXX_COMPILER} ${ssmc_package_python})
  set_tests_properties(package.install_and_consume PROPERTIES LABELS "package" TIMEOUT 600)
endif()
