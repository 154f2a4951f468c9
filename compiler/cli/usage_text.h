#pragma once
// jcfc's help: the whole text (`jcfc --help`), or one command's usage lines, its description
// and options, and the exit status (`jcfc COMMAND --help`, `jcfc help COMMAND`).

#include <string>
#include <string_view>

namespace jcf::cli {

// "" gives the whole text; a command name (isCommand) gives its part.
std::string usageText(std::string_view command = {});

// check, compile, inspect, serve.
bool isCommand(std::string_view word);

}  // namespace jcf::cli
