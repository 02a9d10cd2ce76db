"""Documentation and NumPy buffers."""
import inspect
import pydoc

import numpy as np

import kneewalk as kw


def public():
    return [(n, o) for n, o in vars(kw).items() if not n.startswith("_") and (callable(o) or inspect.isclass(o))]


def test_every_function_class_and_method_is_documented():
    undocumented = []
    for name, obj in public():
        if not (obj.__doc__ or "").strip():
            undocumented.append(name)
        if inspect.isclass(obj) and obj.__module__ == "kneewalk" and not issubclass(obj, (int, Exception)):
            for m, attr in vars(obj).items():
                if not m.startswith("_") and not (getattr(attr, "__doc__", "") or "").strip():
                    undocumented.append(f"{name}.{m}")
    assert undocumented == []


def test_help_names_the_whole_api():
    text = pydoc.render_doc(kw, renderer=pydoc.plaintext)
    for name, _ in public():
        assert name in text


def test_arrays_out_own_the_library_buffers_without_copies():
    d = kw.simulate(steps=1, rate=50.0)
    for name, a in d.items():
        assert isinstance(a, np.ndarray) and a.ndim == 1, name
        assert not a.flags.owndata and type(a.base).__name__ == "PyCapsule", name
    assert d["step"].dtype == np.int64 and d["t"].dtype == np.float64


def test_arrays_in():
    x = np.array([-0.2548, 1.0992, 0.9299])
    assert np.array_equal(kw.poincare_map(x).next, kw.poincare_map(x.tolist()).next)
