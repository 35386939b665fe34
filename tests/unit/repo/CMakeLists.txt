# Checks of the repository itself rather than of the code's behaviour.
add_test(NAME repo.no_shared_citations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_shared_citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.no_shared_citations PROPERTIES LABELS unit TIMEOUT 60)

# Every #include of the layers points downward along ci/layers.txt (it reads the sources only).
add_test(NAME repo.includes_point_downward
         COMMAND ${PROJECT_SOURCE_DIR}/ci/check-includes ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.includes_point_downward PROPERTIES LABELS unit TIMEOUT 60)
