#pragma once
// Invariant checks, after pbrt-v4's CHECK / DCHECK. An invariant is what the code itself
// must keep (a mesh's arrays agree, a contact's force is finite, a step is positive);
// input is validated with Error(Input) instead, never with these.
//   FRACTURE_CHECK(cond, what)   in every build: cheap, O(1) or once per step;
//   FRACTURE_DCHECK(cond, what)  in debug builds (no NDEBUG) and sanitizer builds
//                                (FRACTURE_DCHECKS, set by -DFRACTURE_SANITIZE): may
//                                cost O(n) per step, compiled out of release builds.
// A failed check throws InvariantError naming file, line, the condition and `what`;
// the CLI reports it as an internal error (exit 70): a bug, never the user's input.
#include <stdexcept>
#include <string>

namespace fracture {

class InvariantError : public std::logic_error {
public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void invariantFailed(const char* file, int line, const char* condition, const std::string& what) {
  throw InvariantError(std::string(file) + ":" + std::to_string(line) + ": invariant " + condition + " failed: " +
                       what);
}

}  // namespace fracture

#define FRACTURE_CHECK(condition, what)                                               \
  do {                                                                                \
    if (!(condition)) [[unlikely]]                                                    \
      ::fracture::invariantFailed(__FILE__, __LINE__, #condition, (what));            \
  } while (false)

#if !defined(NDEBUG) || defined(FRACTURE_DCHECKS)
#define FRACTURE_DCHECKS_ENABLED 1
#define FRACTURE_DCHECK(condition, what) FRACTURE_CHECK(condition, what)
#else
#define FRACTURE_DCHECKS_ENABLED 0
#define FRACTURE_DCHECK(condition, what) \
  do {                                   \
  } while (false && (condition))
#endif
