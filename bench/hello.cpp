// The reference for armlint's start-up: a hello-world built by the same compiler with the same
// flags and the same runtime linking (fmt as armlint links it, the C++ runtime linked in), so
// that "armlint over hello-world" measures what armlint itself does before and after its work.
#include <fmt/format.h>

#include <iostream>

int main() {
    std::cout << fmt::format("hello, {}\n", "world");
    return 0;
}
