# The scripts that turn a result database into the repository's results (scripts/paper-claims.py,
# scripts/export-results.sh), run on the quick sweeps' database of the notebooks' fixture.
# They draw through the ssmc Python module (scripts/make-figures.sh), so they need it built.
if(TARGET ssmc AND TARGET ssmc_python)
  foreach(case paper_claims export_results)
    add_test(NAME scripts.${case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_result_scripts.py
                     --ssmc $<TARGET_FILE:ssmc> --source ${CMAKE_SOURCE_DIR}
                     --db ${CMAKE_BINARY_DIR}/tests/notebooks/work/quick.db
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work ${case})
    set_tests_properties(scripts.${case} PROPERTIES LABELS "scripts;slow" TIMEOUT 600
                         FIXTURES_REQUIRED ssmc_quick_db)
  endforeach()
endif()
