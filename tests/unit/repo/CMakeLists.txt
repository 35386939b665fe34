# Checks over the repository's tracked files (git ls-files of the source tree), not over code.
add_test(NAME repo.no_shared_citations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_shared_citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.no_shared_citations PROPERTIES LABELS unit TIMEOUT 60)
