#include "cli/exit_status.h"

#include <stdexcept>

#include "cli/command.h"
#include "core/error.h"

namespace htamp::cli {

int report_exception(const std::exception_ptr& e, std::ostream& err) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    err << "htamp: error: " << x.what() << "\n";
    return kBadInput;
  } catch (const std::exception& x) {
    // Not the input's fault: a broken invariant, an exhausted resource, a bug.
    err << "htamp: internal error: " << x.what() << "\n";
    return kInternalError;
  } catch (...) {
    err << "htamp: internal error: an exception of unknown type\n";
    return kInternalError;
  }
}

}  // namespace htamp::cli
