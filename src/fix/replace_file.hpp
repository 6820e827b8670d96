// Writing a file atomically: a temporary file in the same folder, written and flushed to disk,
// then renamed over the target. A failure at any step leaves the target as it was. --fix rewrites
// checked files this way, and reports written to files are written this way too.
#pragma once

#include <string>

namespace armlint::fix {

struct ReplaceOptions {
    // Test-only: the final rename fails (as it would on a full or read-only file system), so
    // tests can see that the original survives. The command line sets it from the environment
    // (ARMLINT_TEST_FAIL_RENAME).
    bool fail_rename = false;
};

// Keeps the file's mode (and owner, where allowed). A symbolic link keeps pointing at the file,
// which is what gets replaced. False and `error` on failure.
bool replace_file(const std::string& path, const std::string& text, std::string& error,
                  const ReplaceOptions& options = {});

// The same steps for a file that may not exist yet (a report written with --format F=PATH): it
// gets `mode` and the caller's owner. A symbolic link at `path` is replaced, not followed.
bool write_new_file(const std::string& path, const std::string& text, unsigned mode,
                    std::string& error, const ReplaceOptions& options = {});

}  // namespace armlint::fix
