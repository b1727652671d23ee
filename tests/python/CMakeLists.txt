# The Python module's tests (docs/python.md): /usr/bin/python3 -m unittest, one CTest test per test
# module, on the build tree's package (PYTHONPATH) and the ssmc program of the same build.
if(TARGET ssmc_python)
  set(ssmc_python_test_env
      PYTHONPATH=$<TARGET_FILE_DIR:ssmc_python>/..
      SSMC_PROGRAM=$<TARGET_FILE:ssmc>
      SSMC_SOURCE_DIR=${CMAKE_SOURCE_DIR}
      SSMC_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work)
  foreach(module test_env test_vector_env test_problem test_pareto test_results test_gym
          test_sac_example)
    add_test(NAME python.${module}
             COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python.${module} PROPERTIES LABELS "python" TIMEOUT 300
                         ENVIRONMENT "${ssmc_python_test_env}")
  endforeach()
endif()
