// SPDX-License-Identifier: GPL-3.0-or-later
// The message of the InputError a call throws ("" when it throws none): the refusals the tests
// read word for word.
#pragma once
#include <functional>
#include <string>

#include "mumodel/errors.hpp"

namespace mumodel_test {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const mumodel::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace mumodel_test
