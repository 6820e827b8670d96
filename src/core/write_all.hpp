// Writes all of `bytes` to a file descriptor, retrying short writes and EINTR: false when the
// descriptor refuses more (a full disk, a closed pipe: EPIPE with SIGPIPE ignored).
#pragma once

#include <string_view>

namespace armlint {

bool write_all(int fd, std::string_view bytes);

}  // namespace armlint
