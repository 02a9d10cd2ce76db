// The kneed system at K = kSectionColumns + kParamColumns, the variational step with the reference parameters: the sensitivities, the optimiser's gradients.
#include "sim/kneed_system_impl.hpp"

namespace kneewalk::sim {

template class KneedSystem<kSectionColumns + kParamColumns>;
template StepResult kneed_step(const KneedSystem<kSectionColumns + kParamColumns>&, const JointState&, double, double,
                               Sampler*);

}  // namespace kneewalk::sim
