#include "study/pendulum.hpp"

#include "model/kneed_biped.hpp"

namespace kneewalk::study::pendulum {

sim::PendulumRun run(const Config& c) {
  return sim::simulate_double_pendulum(KneedBiped(c.params), c.ref, c.theta0, c.t_end, c.dt);
}

}  // namespace kneewalk::study::pendulum
