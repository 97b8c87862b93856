// The `yagi` command: one entry point, one subcommand per job.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: yagi <command> [options] FILE...\n"
         "\n"
         "commands:\n"
         "  check   report syntax and semantic errors of each program; exit 1 on errors\n"
         "  run     check a program, then execute it against a system interface\n"
         "  console the interactive front-end: declare, run statements, query relations\n"
         "  parse   print the concrete syntax tree of each file; exit 1 on syntax errors\n"
         "\n"
         "Run 'yagi <command> --help' for the options of a command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string command = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "check") {
      return yagi::cli::run_check(args);
    }
    if (command == "run") {
      return yagi::cli::run_run(args);
    }
    if (command == "console") {
      return yagi::cli::run_console(args);
    }
    if (command == "parse") {
      return yagi::cli::run_parse(args);
    }
    if (command == "--help" || command == "-h" || command == "help") {
      print_usage(std::cout);
      return 0;
    }
    std::cerr << "yagi: unknown command '" << command << "'\n";
    print_usage(std::cerr);
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "yagi: " << error.what() << "\n";
    return 2;
  }
}
