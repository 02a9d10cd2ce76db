"""The knee reference of least specific resistance (beyond the paper), as `kneewalk optimize`:
eq. (4)'s (A_m, delta) with T_set held, from one start, under the default limits (stability,
settling, clearance, knee torque).

    python3 examples/python/optimize.py
"""
import kneewalk as kw

result = kw.optimize(starts=1, fix=["Tset"])
print(result)
best = result.to_dict()["best"]
print("optimum:", result.reference)
print(f"  specific resistance {result.specific_resistance:.4f} "
      f"against the paper's {result.to_dict()['paper']['specific_resistance']:.4f}")
gait = kw.fixed_point(reference=result.reference)
assert gait.stable and abs(gait.descriptors.specific_resistance - result.specific_resistance) < 1e-9
