"""The paper's gait (Section 5.2): its fixed point, Floquet multipliers and descriptors, and the
same for a walker of one's own, its parameters given as a plain dict.

    python3 examples/python/fixed_point.py
"""
import kneewalk as kw

paper = kw.fixed_point()
print("the paper's gait:", paper)
print("  post-impact state (theta1, dtheta1, dtheta2):", paper.section)
print("  multipliers |mu|:", [round(abs(m), 6) for m in paper.multipliers])
d = paper.descriptors
print(f"  T = {d.step_period:.4f} s, V = {d.speed:.4f} m/s, specific resistance {d.specific_resistance:.4f}")

# A smaller foot and a deeper bend (Section 6.1's neighbourhood), parameters as plain dicts.
own = kw.fixed_point(params={"R": 0.45}, reference={"Am": 1.25})
print("a walker of one's own:", own, "stable" if own.stable else "unstable")
assert own.stable, "this gait is expected to be stable"
