#pragma once
// The command line's and the figure stages' view of a study's progress: a bar on a terminal per
// phase, labelled with the phase's name ("basin", "sweep Am"), silent when stderr is no
// terminal. Each bar finishes its line when its phase's last unit is done, or at the next phase.
#include "study/progress.hpp"

namespace kneewalk::figures {

study::Progress terminal_progress();

}  // namespace kneewalk::figures
