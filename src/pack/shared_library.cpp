#include "pack/shared_library.hpp"

#include <dlfcn.h>

namespace armlint {

std::unique_ptr<SharedLibrary> SharedLibrary::open(const char* soname, std::string& error) {
    void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        error = why ? why : soname;
        return nullptr;
    }
    return std::unique_ptr<SharedLibrary>(new SharedLibrary(handle));
}

// The library stays loaded until the process ends: libraries such as libgit2 register exit
// handlers, which must still be there when they run.
SharedLibrary::~SharedLibrary() = default;

void* SharedLibrary::address(const char* name) const {
    return dlsym(handle_, name);
}

}  // namespace armlint
