# Warning flags for the project's own code. Third-party headers are SYSTEM includes.
add_library(ispg_warnings INTERFACE)
target_compile_options(ispg_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
