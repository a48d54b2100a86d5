# Docs: every section reference in the tree (a page of docs/ followed by a quoted section) names a heading of that page
# (check_doc_refs.py says what counts as a reference and as naming a heading); the
# self-test shows the checker finds the kinds of broken reference it claims to.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.section_references
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.section_references_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.py --self-test)

# docs/architecture.md against the code: no #include of world/host points up a layer ("Host layers"),
# and every CMake link of plugin/ and world/ is one the folder's row allows, no row naming a link
# that is not there ("Map"); the self-test shows both checks find what they claim to.
add_test(NAME docs.architecture_includes
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py ${PROJECT_SOURCE_DIR} includes)
add_test(NAME docs.architecture_targets
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py ${PROJECT_SOURCE_DIR} targets)
add_test(NAME docs.architecture_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py --self-test)
