#pragma once

// Signal templates, shared by the sim backend and the ROS plug-in: a value written in a
// script or mapping in which `$0`…`$9` stand for the capture groups of the regular expression
// that matched the signal, and `$$` for a literal `$`.

#include <regex>
#include <string>

namespace yagi::runtime::backends {

/// Replaces `$0`…`$9` in `text` by `groups` (missing groups are empty) and `$$` by `$`; any
/// other `$` stays as it is.
std::string substitute_groups(const std::string& text, const std::smatch& groups);

/// The highest `$N` group `text` uses, or -1 when it uses none.
int highest_group(const std::string& text);

}  // namespace yagi::runtime::backends
