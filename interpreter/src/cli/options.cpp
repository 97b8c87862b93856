#include <iostream>

#include "commands.hpp"

namespace po = boost::program_options;

namespace yagi::cli {

std::optional<int> parse_options(const std::string& command, const po::options_description& options,
                                 int max_files, const std::vector<std::string>& args,
                                 po::variables_map& vm) {
  po::positional_options_description positional;
  positional.add("file", max_files);
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "yagi " << command << ": " << error.what() << "\n" << options;
    return kUsageOrIo;
  }
  if (vm.count("help") != 0U) {
    std::cout << options;
    return kOk;
  }
  return std::nullopt;
}

}  // namespace yagi::cli
