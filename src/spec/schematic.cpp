#include "spec/schematic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace kneewalk::figures {

namespace {

constexpr std::array<std::pair<Mark, std::string_view>, 15> kMarkNames{{
    {Mark::Link, "link"},
    {Mark::Virtual, "virtual"},
    {Mark::Guide, "guide"},
    {Mark::Arc, "arc"},
    {Mark::Mass, "mass"},
    {Mark::Joint, "joint"},
    {Mark::Centre, "centre"},
    {Mark::Slider, "slider"},
    {Mark::Ground, "ground"},
    {Mark::Ceiling, "ceiling"},
    {Mark::Dimension, "dimension"},
    {Mark::Angle, "angle"},
    {Mark::Arrow, "arrow"},
    {Mark::Label, "label"},
    {Mark::Title, "title"},
}};

constexpr std::array<std::string_view, 10> kPlaces{"", "c", "n", "ne", "e", "se", "s", "sw", "w", "nw"};

}  // namespace

Vec2 direction(double angle) { return {std::sin(angle), std::cos(angle)}; }

std::string_view to_string(Mark m) {
  for (const auto& [mark, name] : kMarkNames)
    if (mark == m) return name;
  return "unknown";
}

Schematic& Schematic::panel(int index, std::string title) {
  panel_ = index;
  return add(Mark::Title, {}, {}, 0.0, std::move(title));
}

Schematic& Schematic::add(Mark mark, Vec2 a, Vec2 b, double value, std::string label, std::string place) {
  marks_.push_back({panel_, mark, a, b, value, std::move(label), std::move(place)});
  return *this;
}

Schematic& Schematic::foot(Vec2 centre, double radius, double leg_angle, double half_span) {
  const double down = leg_angle + std::numbers::pi;
  return add(Mark::Arc, centre, {down - half_span, down + half_span}, radius);
}

Schematic& Schematic::angle_from_vertical(Vec2 vertex, double angle, double radius, std::string label, bool up,
                                          std::string place) {
  const double from = up ? 0.0 : std::numbers::pi;
  const double guide = 1.6 * radius * (up ? 1.0 : -1.0);
  add(Mark::Guide, vertex, {vertex.x, vertex.z + guide});
  return add(Mark::Angle, vertex, {from, from + angle}, radius, std::move(label), std::move(place));
}

Schematic& Schematic::dimension(Vec2 a, Vec2 b, double offset, std::string label, std::string place) {
  return add(Mark::Dimension, a, b, offset, std::move(label), std::move(place));
}

int Schematic::panels() const {
  int n = 0;
  for (const SchematicMark& m : marks_) n = std::max(n, m.panel + 1);
  return n;
}

io::Dataset Schematic::dataset() const {
  io::Dataset d({"panel", "mark", "x1", "z1", "x2", "z2", "value", "place", "label"});
  for (const SchematicMark& m : marks_)
    d.add_row({std::to_string(m.panel), std::string(to_string(m.mark)), io::number(m.a.x), io::number(m.a.z),
               io::number(m.b.x), io::number(m.b.z), io::number(m.value), m.place, m.label});
  return d;
}

Schematic Schematic::from_dataset(const io::Dataset& d) {
  const auto panel = d.numbers("panel"), x1 = d.numbers("x1"), z1 = d.numbers("z1"), x2 = d.numbers("x2"),
             z2 = d.numbers("z2"), value = d.numbers("value");
  const auto mark = d.strings("mark"), place = d.strings("place"), label = d.strings("label");
  Schematic s;
  for (std::size_t r = 0; r < d.rows(); ++r) {
    const auto named =
        std::find_if(kMarkNames.begin(), kMarkNames.end(), [&](const auto& entry) { return entry.second == mark[r]; });
    if (named == kMarkNames.end())
      throw std::runtime_error("schematic row " + std::to_string(r + 1) + ": unknown mark '" + mark[r] + "'");
    if (std::find(kPlaces.begin(), kPlaces.end(), place[r]) == kPlaces.end())
      throw std::runtime_error("schematic row " + std::to_string(r + 1) + ": unknown place '" + place[r] + "'");
    s.marks_.push_back(
        {static_cast<int>(panel[r]), named->first, {x1[r], z1[r]}, {x2[r], z2[r]}, value[r], label[r], place[r]});
  }
  return s;
}

}  // namespace kneewalk::figures
