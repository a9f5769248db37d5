# Every "docs/derivations.md (Dn)" citation in the sources names an equation the document defines,
# and no C++ source cites a document outside the repository.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME DerivationsTest.EveryCitationNamesAnEquationOfTheDocument
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_derivation_citations.py ${PROJECT_SOURCE_DIR})
