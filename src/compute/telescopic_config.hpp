#pragma once
// The telescopic-leg biped of a figure spec: its assumed parameters from the file the spec's
// `parameters` key names relative to the spec (paper/telescopic.toml for Figs. 3–4, so that one
// file holds them), as the telescopic study's config. The front ends read them here; the study
// reads no file.
#include "spec/spec.hpp"
#include "study/telescopic.hpp"

namespace kneewalk::figures {

// Every value must be in the file ([model] l, m, mH, b1, g; [reference] Am, Tset): no silent
// defaults. Throws std::runtime_error naming the file and key, ParameterError on bad values.
study::telescopic::Setup telescopic_setup(const Spec& spec);

// The setup, with the spec's simulation.start (θ1, θ̇1, θ̇2) as Newton's guess when it holds
// three numbers, and the spec's path as the config's source.
study::telescopic::Config telescopic_config(const Spec& spec);

}  // namespace kneewalk::figures
