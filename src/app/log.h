// Where glint's messages go: stderr at the level the command line chose (-q: errors and warnings;
// the default adds what was done; -v adds the details), and with --log-file also a file, each
// line with its UTC time, the render progress in plain lines included.
#pragma once

#include <string>

namespace glint::cli {

enum class LogLevel { Quiet, Normal, Verbose };

// Takes -q/--quiet, -v/--verbose and --log-file FILE out of argv (after the command), so every
// command has them; opens the log file (appending) or throws a UsageError saying why not.
void configure_log(int& argc, char** argv);
LogLevel log_level();

// One line each, without its newline.
void log_error(const std::string& line);
void log_warning(const std::string& line);
void log_info(const std::string& line);
void log_detail(const std::string& line);
// A line for the log file only (the terminal shows the same thing redrawn in place).
void log_file_only(const std::string& line);
bool log_file_open();

}  // namespace glint::cli
