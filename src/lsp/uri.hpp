// file:// URIs (RFC 8089, as editors send them) and the paths they name.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace armlint::lsp {

// The absolute, normalised path of a file:// URI (percent-escapes decoded); none for another
// scheme or a URI that is not absolute.
std::optional<std::string> path_of_uri(std::string_view uri);

// The file:// URI of an absolute path, escaping what a URI path cannot hold.
std::string uri_of_path(std::string_view path);

}  // namespace armlint::lsp
