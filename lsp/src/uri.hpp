#pragma once

// file:// URIs <-> file system paths. A URI of another scheme (an untitled buffer) stands for
// itself: its "path" is the URI text, which only the overlay of open documents can serve.

#include <string>

namespace yagi::lsp {

std::string path_of_uri(const std::string& uri);
std::string uri_of_path(const std::string& path);

}  // namespace yagi::lsp
