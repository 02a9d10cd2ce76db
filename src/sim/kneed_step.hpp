#pragma once
// One step of the kneed system for each column count: the value step (K = 0) and the variational
// steps (K = 3, 6). Each is compiled in a translation unit of its own (kneed_system_*.cpp), so a
// caller of the step never instantiates the integrator.
#include "sim/walker.hpp"

namespace kneewalk::sim {

template <int K>
StepResult kneed_step(const KneedSystem<K>& system, const JointState& start, double x_foot, double t0,
                      Sampler* sampler);

extern template StepResult kneed_step(const KneedSystem<0>&, const JointState&, double, double, Sampler*);
extern template StepResult kneed_step(const KneedSystem<kSectionColumns>&, const JointState&, double, double, Sampler*);
extern template StepResult kneed_step(const KneedSystem<kSectionColumns + kParamColumns>&, const JointState&, double,
                                      double, Sampler*);

}  // namespace kneewalk::sim
