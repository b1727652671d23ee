# The study notebooks executed headless (scripts/make-figures.sh) on databases that the ssmc program
# writes with the quick sweeps: every notebook runs, every expected figure exists, a missing study
# is one clear message, and the figures' hypervolumes equal `ssmc report`'s (docs/notebooks.md).
# They draw through the ssmc Python module (scripts/make-figures.sh), so they need it built.
if(TARGET ssmc AND TARGET ssmc_python)
  set(ssmc_notebook_test ${CMAKE_CURRENT_SOURCE_DIR}/test_notebooks.py)
  set(ssmc_notebook_work ${CMAKE_CURRENT_BINARY_DIR}/work)
  foreach(case quick_database every_notebook hypervolume_matches_report missing_study
          foreign_file)
    add_test(NAME notebooks.${case}
             COMMAND /usr/bin/python3 ${ssmc_notebook_test} --ssmc $<TARGET_FILE:ssmc>
                     --source ${CMAKE_SOURCE_DIR} --work ${ssmc_notebook_work} ${case})
    set_tests_properties(notebooks.${case} PROPERTIES LABELS "notebooks;slow" TIMEOUT 3000)
  endforeach()
  # One database from the quick sweeps, shared by the tests that read it.
  set_tests_properties(notebooks.quick_database PROPERTIES FIXTURES_SETUP ssmc_quick_db COST 1000)
  set_tests_properties(notebooks.every_notebook notebooks.hypervolume_matches_report
                       PROPERTIES FIXTURES_REQUIRED ssmc_quick_db)
endif()
