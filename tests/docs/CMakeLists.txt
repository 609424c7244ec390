# Every document and heading the sources cite exists in the repository (check_citations.sh).
add_test(NAME docs_citations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh ${PROJECT_SOURCE_DIR})
