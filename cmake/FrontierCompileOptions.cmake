# Compiler options shared by every Frontier target: warnings (errors with FRONTIER_WERROR), sanitizers
# (FRONTIER_SANITIZE), and -fno-math-errno, which numerical code wants anyway: it lets the compiler treat
# sin, cos, sqrt... as pure functions, so repeated calls on the same argument are computed once.
add_library(frontier_compile_options INTERFACE)
add_library(frontier::compile_options ALIAS frontier_compile_options)
target_compile_options(frontier_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -fno-math-errno)
# Position-independent code (the Python module links the libraries too) without assuming that a library's
# own functions may be replaced when it is loaded, so that calls within it are still inlined.
if(CMAKE_POSITION_INDEPENDENT_CODE)
  target_compile_options(frontier_compile_options INTERFACE -fno-semantic-interposition)
endif()
if(FRONTIER_WERROR)
  target_compile_options(frontier_compile_options INTERFACE -Werror)
endif()
if(FRONTIER_SANITIZE)
  target_compile_options(frontier_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(frontier_compile_options INTERFACE -fsanitize=address,undefined)
  # GCC's flow analysis gives false positives under the sanitizers' instrumentation, inside the standard
  # library (std::regex: maybe-uninitialized) and LLVM's headers (ExternalASTSource.h: nonnull). The
  # Release build keeps both warnings as errors.
  target_compile_options(frontier_compile_options INTERFACE -Wno-maybe-uninitialized -Wno-nonnull)
endif()
