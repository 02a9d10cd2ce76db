#pragma once
// How an analysis reports its progress without knowing about terminals: the caller passes a
// function that is called once per finished unit of work (a grid point, a ball direction, a
// swept value), from any worker thread, so it must be thread-safe. The caller chose the work,
// so it knows the total. Empty: nobody is listening.
#include <functional>

namespace kneewalk::analysis {
using ProgressFn = std::function<void()>;
}  // namespace kneewalk::analysis
