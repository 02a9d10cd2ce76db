#pragma once
// The figure registry's one table, one row a figure: its id (paper/specs/<id>.toml, or
// paper/extra/<id>.toml for the studies beyond the paper), its compute stage (src/compute,
// figure_data.hpp) and its render stage (render/draw, figure_render.hpp).
// KNEEWALK_FIGURE_TABLE(ROW) expands ROW(id, compute, render) for every row. data_stages.cpp
// keeps the compute column and render_stages.cpp the render column, so `kneewalk` links no
// renderer and the two halves cannot list different ids. Each id has its contract in
// src/spec/figure_contract.cpp (tests/draw/contract_test.cpp checks that they agree).
#define KNEEWALK_FIGURE_TABLE(ROW)                           \
  ROW("fig01", fig01_data, schematic_render)                 \
  ROW("fig02", fig02_data, fig02_render)                     \
  ROW("fig03", fig03_data, schematic_render)                 \
  ROW("fig04", fig04_data, fig04_render)                     \
  ROW("fig05", fig05_data, schematic_render)                 \
  ROW("fig06", double_pendulum_data, double_pendulum_render) \
  ROW("fig07", double_pendulum_data, double_pendulum_render) \
  ROW("fig08", double_pendulum_data, double_pendulum_render) \
  ROW("fig09", fig09_data, fig09_render)                     \
  ROW("fig10", fig10_data, fig10_render)                     \
  ROW("fig11", fig11_data, fig11_render)                     \
  ROW("fig12", fig12_data, fig12_render)                     \
  ROW("fig13", fig13_data, fig13_render)                     \
  ROW("fig14", fig14_data, fig14_render)                     \
  ROW("fig15", fig15_data, fig15_render)                     \
  ROW("fig16", fig16_data, schematic_render)                 \
  ROW("basin3d", basin3d_data, basin3d_render)               \
  ROW("optimize", optimize_data, optimize_render)            \
  ROW("orbit_am", orbit_data, orbit_render)                  \
  ROW("orbit_delta", orbit_data, orbit_render)               \
  ROW("dfc_region", dfc_region_data, dfc_region_render)      \
  ROW("dfc_compare", dfc_compare_data, dfc_compare_render)   \
  ROW("dfc_basin", dfc_basin_data, dfc_basin_render)         \
  ROW("gsn", gsn_data, gsn_render)                           \
  ROW("mfpt", mfpt_data, mfpt_render)                        \
  ROW("speed_radius", speed_radius_data, speed_radius_render)
