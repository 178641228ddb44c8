// Whole-file reading for every input the project loads (PDDL, problems, plans, experiments).
#pragma once

#include <string>

namespace htamp {

// The file's bytes. A file that cannot be opened is an InputError at `path`: "cannot read file".
std::string read_text_file(const std::string& path);

}  // namespace htamp
