# sph_warnings: the warning set every first-party target links privately.
add_library(sph_warnings INTERFACE)
target_compile_options(sph_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wall -Wextra -Wpedantic>)

# sph_sanitizers: AddressSanitizer + UBSan when SPH_ENABLE_SANITIZERS is on.
add_library(sph_sanitizers INTERFACE)
if(SPH_ENABLE_SANITIZERS)
  target_compile_options(sph_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(sph_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS sph_warnings sph_sanitizers EXPORT sphTargets)
