# SPDX-License-Identifier: GPL-3.0-or-later
# tests/layering: core reaches no area and the areas of libcommon reach only core, in their
# includes and their links (check_layers.py), and the check finds what it should
# (check_layers_test.py).
find_program(MUMODEL_PYTHON3 python3 REQUIRED)
add_test(NAME Layering.AreasReachOnlyCore COMMAND ${MUMODEL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
  --source ${CMAKE_SOURCE_DIR})
add_test(NAME Layering.CheckFindsWhatItShould COMMAND ${MUMODEL_PYTHON3}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
set_tests_properties(Layering.AreasReachOnlyCore Layering.CheckFindsWhatItShould PROPERTIES TIMEOUT 60)
