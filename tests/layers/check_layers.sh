#!/usr/bin/env bash
# check_layers.sh CXX BUILD_DIR: the include roots of cmake/layers.cmake enforce the directions.
# For each (library, header, expected) row, compiles a one-line file against that library's
# include root alone (preprocessed): an allowed header is found with all it includes, a
# forbidden one is not found.
set -uo pipefail
cxx=$1; roots=$2/include-roots; fail=0
flags=$(pkg-config --cflags eigen3 cairo pangocairo 2>/dev/null)
check() {  # library header allowed|forbidden
  local out
  out=$(echo "#include \"$2\"" | "$cxx" -std=c++20 -E -o /dev/null -I "$roots/$1" $flags -x c++ - 2>&1)
  local rc=$?
  if [ "$3" = allowed ] && [ $rc -ne 0 ]; then echo "FAIL: $1 cannot include $2: $out" | head -3; fail=1; fi
  if [ "$3" = forbidden ]; then
    if [ $rc -eq 0 ]; then echo "FAIL: $1 can include $2"; fail=1;
    elif ! grep -q "No such file" <<<"$out"; then echo "FAIL: $1 including $2 failed otherwise: $out" | head -3; fail=1; fi
  fi
}
check kneewalk_model    geometry/pose.hpp        allowed
check kneewalk_model    sim/walker.hpp           forbidden
check kneewalk_model    io/dataset.hpp           forbidden
check kneewalk_sim      model/kneed_biped.hpp    allowed
check kneewalk_sim      analysis/gait.hpp        forbidden
check kneewalk_analysis sim/walker.hpp           allowed
check kneewalk_analysis io/dataset.hpp           forbidden
check kneewalk_analysis study/basin.hpp          forbidden
check kneewalk_io       model/params.hpp         forbidden
check kneewalk_study    analysis/basin.hpp       allowed
check kneewalk_study    io/dataset.hpp           allowed
check kneewalk_study    spec/spec.hpp            allowed
check kneewalk_study    figures/figure_data.hpp  forbidden
check kneewalk_plot     io/dataset.hpp           allowed
check kneewalk_plot     geometry/pose.hpp        allowed
check kneewalk_plot     model/params.hpp         forbidden
check kneewalk_plot     sim/walker.hpp           forbidden
check kneewalk_plot     analysis/gait.hpp        forbidden
check kneewalk_video    plot/text.hpp            allowed
check kneewalk_video    sim/walker.hpp           forbidden
check kneewalk_video    analysis/gait.hpp        forbidden
check kneewalk_draw spec/spec.hpp           allowed
check kneewalk_draw sim/walker.hpp          forbidden
check kneewalk_draw analysis/basin.hpp      forbidden
check kneewalk_draw study/sweep.hpp         forbidden
check kneewalk_report   spec/spec.hpp            allowed
check kneewalk_report   study/sweep.hpp          forbidden
[ $fail -eq 0 ] && echo "layers: every direction holds"
exit $fail
