// `yagi parse FILE...`: the concrete syntax tree, for debugging the grammar and tools.

#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

namespace {

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return !in.bad();
}

}  // namespace

int run_parse(const std::vector<std::string>& args) {
  po::options_description options("yagi parse [options] FILE...");
  options.add_options()("help,h", "show this help")("quiet,q", "print nothing but syntax errors")(
      "file", po::value<std::vector<std::string>>()->default_value({}, ""), "input files");
  po::variables_map vm;
  if (auto exit = parse_options("parse", options, -1, args, vm)) return *exit;
  const auto& files = vm["file"].as<std::vector<std::string>>();
  if (files.empty()) {
    std::cerr << "yagi parse: no input files\n" << options;
    return kUsageOrIo;
  }
  int status = kOk;
  for (const std::string& path : files) {
    std::string text;
    if (!read_file(path, text)) {
      std::cerr << path << ": cannot read file\n";
      status = kUsageOrIo;
      continue;
    }
    const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(std::move(text));
    if (vm.count("quiet") == 0U) {
      std::cout << syntax::sexp(tree.root()) << "\n";
    }
    for (TSNode error : syntax::error_nodes(tree.root())) {
      const TSPoint at = ts_node_start_point(error);
      std::cerr << path << ":" << at.row + 1 << ":" << at.column + 1 << ": syntax error ("
                << (ts_node_is_missing(error) ? "missing " : "unexpected ") << ts_node_type(error)
                << ")\n";
      if (status == kOk) {
        status = kFindings;
      }
    }
  }
  return status;
}

}  // namespace yagi::cli
