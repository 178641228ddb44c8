// libFuzzer target: the PDDL parser. The input is a domain, optionally followed by a NUL byte and a
// problem for it. Anything but a parse or an InputError (a crash, a sanitizer report, another
// exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "pddl/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const size_t nul = text.find('\0');
  try {
    const htamp::pddl::Domain d = htamp::pddl::parse_domain(text.substr(0, nul), "domain.pddl");
    if (nul != std::string_view::npos) htamp::pddl::parse_problem(text.substr(nul + 1), "problem.pddl", d);
  } catch (const htamp::InputError&) {
  }
  return 0;
}
