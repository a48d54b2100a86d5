# Docs: every section reference in the tree (a page of docs/ followed by a quoted section) names a heading of that page
# (check_doc_refs.py says what counts as a reference and as naming a heading); the
# self-test shows the checker finds the kinds of broken reference it claims to.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.section_references
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.section_references_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py --self-test)
