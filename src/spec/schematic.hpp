#pragma once
// Schematic figures (Figs. 1, 3, 5, 16) as data: a labelled line drawing of a model's geometry.
// The compute stage builds it from the model's own kinematics at a representative posture, so it
// stays true to the parameters; the render stage only draws it. One dataset row per mark,
// lengths in metres, x along the walking direction, z up.
#include <string>
#include <string_view>
#include <vector>

#include "io/dataset.hpp"
#include "geometry/pose.hpp"

namespace kneewalk::figures {

// Directions are angles from the upward vertical, positive toward +x: the models' convention,
// in which a segment at angle θ points from its lower end toward the hip along (sin θ, cos θ).
Vec2 direction(double angle);

enum class Mark {
  Link,       // rigid segment a -> b
  Virtual,    // virtual segment a -> b (dashed), e.g. pivot to centre of mass
  Guide,      // thin reference line a -> b (the verticals that angles are measured from)
  Arc,        // circular arc about a, radius `value`, from direction b.x to direction b.z
  Mass,       // point mass at a, `value` its mass [kg]
  Joint,      // revolute joint at a
  Centre,     // marked centre at a (foot centre, centre of mass)
  Slider,     // prismatic joint: a sleeve along a -> b
  Ground,     // ground z = a.z from x = a.x to b.x, hatched below
  Ceiling,    // fixed support z = a.z from x = a.x to b.x, hatched above
  Dimension,  // the length |b − a|, drawn `value` to the left of a -> b
  Angle,      // angle at vertex a from direction b.x to direction b.z, arc radius `value`
  Arrow,      // arrow a -> b, label at its head
  Label,      // text at a
  Title,      // the panel's title
};
std::string_view to_string(Mark m);

// Where a label sits relative to its anchor point: a compass direction (n, ne, e, se, s, sw, w,
// nw) or c (centred on it); empty: the mark's natural place (beside the arc, outside the dimension).
struct SchematicMark {
  int panel = 0;
  Mark mark = Mark::Label;
  Vec2 a, b;
  double value = 0.0;
  std::string label;  // Pango markup
  std::string place;
};

class Schematic {
 public:
  // Marks added from now on belong to panel `index`, titled `title`.
  Schematic& panel(int index, std::string title);

  Schematic& add(Mark mark, Vec2 a, Vec2 b = {}, double value = 0.0, std::string label = {}, std::string place = {});
  // The sole of a semicircular foot: the arc about its centre, `half_span` either side of the
  // leg's end (the whole semicircle of a large foot would hide the legs).
  Schematic& foot(Vec2 centre, double radius, double leg_angle, double half_span = 0.7);
  // The vertical through `vertex` (up, or down for a hanging segment) and the angle from it to a
  // segment at `angle`.
  Schematic& angle_from_vertical(Vec2 vertex, double angle, double radius, std::string label, bool up = true,
                                 std::string place = {});
  Schematic& dimension(Vec2 a, Vec2 b, double offset, std::string label, std::string place = {});

  const std::vector<SchematicMark>& marks() const { return marks_; }
  int panels() const;

  io::Dataset dataset() const;
  // Throws std::runtime_error naming the row on an unknown mark or place.
  static Schematic from_dataset(const io::Dataset& d);

 private:
  int panel_ = 0;
  std::vector<SchematicMark> marks_;
};

}  // namespace kneewalk::figures
