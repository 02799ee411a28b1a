# SPDX-License-Identifier: GPL-3.0-or-later
# tests/docs: every path the documents and source comments name exists, nothing points outside
# the repository (check_paths.py), and the check finds what it should (check_paths_test.py).
find_program(MUMODEL_PYTHON3 python3 REQUIRED)
add_test(NAME Docs.PathsExist COMMAND ${MUMODEL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_paths.py
  --source ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.PathCheckFindsWhatItShould COMMAND ${MUMODEL_PYTHON3}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_paths_test.py)
set_tests_properties(Docs.PathsExist Docs.PathCheckFindsWhatItShould PROPERTIES TIMEOUT 120)
