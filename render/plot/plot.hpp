#pragma once
// kneewalk_plot in one include: figures, axes, artists, stick diagrams,
// provenance helpers and image comparison.
#include "plot/axes.hpp"
#include "plot/figure.hpp"
#include "plot/image_compare.hpp"
#include "plot/output.hpp"
#include "plot/png_meta.hpp"
#include "plot/stick.hpp"
#include "plot/style.hpp"
#include "plot/ticks.hpp"
