// A shared library opened at run time (dlopen) instead of at start-up. libgit2 and libzip are
// needed only by directory walks inside a repository and by archives, and linking them would
// cost every run their start-up (about 8 ms and 3 ms here, against a 5 ms budget for a
// pre-commit run on one file).
#pragma once

#include <memory>
#include <string>

namespace armlint {

class SharedLibrary {
  public:
    // Opens the library with this SONAME; nullptr (and `error`) when it cannot be loaded.
    static std::unique_ptr<SharedLibrary> open(const char* soname, std::string& error);
    ~SharedLibrary();  // keeps the library loaded (see the .cpp)
    SharedLibrary(const SharedLibrary&) = delete;
    SharedLibrary& operator=(const SharedLibrary&) = delete;

    // The function `name`, typed as `Function` (a function type taken from the library's own
    // header, e.g. decltype(git_libgit2_init)); nullptr when the library lacks it.
    template <typename Function>
    Function* function(const char* name) const {
        return reinterpret_cast<Function*>(address(name));
    }

  private:
    explicit SharedLibrary(void* handle) : handle_(handle) {}
    void* address(const char* name) const;
    void* handle_;
};

}  // namespace armlint
