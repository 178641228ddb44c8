// What the htamp command prints and returns for an exception that reached main.
#pragma once

#include <exception>
#include <ostream>

namespace htamp::cli {

// 2 (bad input) for an htamp::InputError, printed as "htamp: error: file:line:col: message";
// 4 (internal error) for anything else, printed as "htamp: internal error: message".
int report_exception(const std::exception_ptr& e, std::ostream& err);

}  // namespace htamp::cli
