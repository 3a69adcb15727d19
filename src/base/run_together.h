// Runs two jobs at once: natively the second on a thread of its own, in the wasm build (which
// is single-threaded) one after the other. For the few passes over a million atoms whose
// halves touch separate memory: formatting a big array's text, filling bond arrays.
// An exception from either job is rethrown here after both have ended.
#pragma once

#include <exception>
#include <utility>

#if !defined(__EMSCRIPTEN__)
#include <thread>
#endif

namespace sx3d {

// Whether run_together's jobs really run at once: where not, splitting work for it only costs.
#if defined(__EMSCRIPTEN__)
inline constexpr bool kRunsTogether = false;
#else
inline constexpr bool kRunsTogether = true;
#endif

template <typename First, typename Second>
void run_together(First&& first, Second&& second) {
#if defined(__EMSCRIPTEN__)
  first();
  second();
#else
  std::exception_ptr second_error;
  std::thread worker([&] {
    try {
      second();
    } catch (...) {
      second_error = std::current_exception();
    }
  });
  std::exception_ptr first_error;
  try {
    first();
  } catch (...) {
    first_error = std::current_exception();
  }
  worker.join();
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
#endif
}

}  // namespace sx3d
