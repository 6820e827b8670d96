// Rewriting a checked file in place for --fix, atomically: a temporary file in the same folder,
// written and flushed to disk, then renamed over the original. A failure at any step leaves the
// original as it was.
#pragma once

#include <string>

namespace armlint::cli {

// Keeps the file's mode (and owner, where allowed). A symbolic link keeps pointing at the file,
// which is what gets replaced. False and `error` on failure.
//
// Test-only: with ARMLINT_TEST_FAIL_RENAME set in the environment, the final rename fails (as
// it would on a full or read-only file system), so tests can see that the original survives.
bool replace_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace armlint::cli
