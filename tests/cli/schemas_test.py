#!/usr/bin/env python3
"""Every JSON a command prints and every sidecar it writes, from the real binary at small
resolutions, validated against its schema in docs/schemas/ (Debian's python3-jsonschema).

Usage: schemas_test.py KNEEWALK SCHEMA_DIR
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

import jsonschema


def load_schemas(folder):
    schemas = {}
    for path in sorted(glob.glob(os.path.join(folder, "*.schema.json"))):
        with open(path) as f:
            s = json.load(f)
        jsonschema.Draft202012Validator.check_schema(s)
        schemas[os.path.basename(path)[: -len(".schema.json")]] = s
    return schemas


def validator(schemas, name):
    schema = schemas[name]
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource

        registry = Registry().with_resources((s["$id"], Resource.from_contents(s)) for s in schemas.values())
        return jsonschema.Draft202012Validator(schema, registry=registry)
    except ImportError:  # Debian 12's 4.10
        store = {s["$id"]: s for s in schemas.values()}
        resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
        return jsonschema.Draft202012Validator(schema, resolver=resolver)


def main():
    kneewalk, folder = os.path.abspath(sys.argv[1]), sys.argv[2]
    schemas = load_schemas(folder)
    failures, checked = [], []
    work = tempfile.mkdtemp(prefix="kneewalk_schemas_")

    def run(*args):
        r = subprocess.run([kneewalk, *args], cwd=work, capture_output=True, text=True)
        if r.returncode != 0:
            failures.append("kneewalk %s: exit %d: %s" % (" ".join(args), r.returncode, r.stderr.strip()))
        return r.stdout

    def check(name, document, what):
        try:
            instance = json.loads(document) if isinstance(document, str) else document
        except json.JSONDecodeError as e:
            failures.append("%s: not JSON: %s" % (what, e))
            return
        errors = sorted(validator(schemas, name).iter_errors(instance), key=lambda e: list(e.path))
        for e in errors[:5]:
            failures.append("%s against %s.schema.json: %s at /%s" % (what, name, e.message, "/".join(map(str, e.path))))
        checked.append((what, name))

    def sidecar(name, csv):
        path = os.path.join(work, csv + ".json")
        if not os.path.exists(path):
            failures.append("%s: no sidecar" % csv)
            return
        with open(path) as f:
            check(name, f.read(), csv + ".json")

    # What the commands print.
    check("fixed-point", run("fixed-point", "--json"), "fixed-point --json")
    check("fixed-point", run("fixed-point", "--json", "--sensitivities", "--am", "1.35", "--scuffing", "ignored",
                             "--dfc-gain", "2"), "fixed-point --json --sensitivities --dfc-gain 2")
    run("fixed-point", "--json", "-o", "fp.json")
    with open(os.path.join(work, "fp.json")) as f:
        check("fixed-point", f.read(), "fixed-point --json -o fp.json")
    check("basin-ball", run("basin-ball", "--directions", "6", "-q", "-j", "2", "--json", "-o", "ball.csv"), "basin-ball --json")
    sidecar("basin-ball.sidecar", "ball.csv")
    check("gsn", run("gsn", "--json"), "gsn --json")
    check("gsn", run("gsn", "--json", "--check-sigma", "0.0002", "--check-walks", "2", "--check-steps", "120", "-j", "2"),
          "gsn --json --check-sigma")
    check("mfpt", run("mfpt", "--sigma", "0.002", "--walks", "4", "--cap", "20", "-q", "--json", "-o", "mfpt.csv"), "mfpt --json")
    sidecar("mfpt.sidecar", "mfpt.csv")
    for i in range(2):
        run("mfpt", "--sigma", "0.002", "--walks", "4", "--cap", "20", "-q", "--shard", "%d/2" % i, "-o", "part%d.csv" % i)
        sidecar("mfpt.sidecar", "part%d.csv" % i)
    check("mfpt-merge", run("mfpt-merge", "part0.csv", "part1.csv", "--json", "-o", "merged.csv"), "mfpt-merge --json")
    sidecar("mfpt.sidecar", "merged.csv")
    check("optimize", run("optimize", "--starts", "1", "-q", "-j", "2", "--json"), "optimize --json")
    check("sweep", run("sweep", "--param", "Am", "--from", "1.2", "--to", "1.25", "--step", "0.05", "--foot-radii",
                       "0.45,0.5", "-q", "-j", "2", "--json"), "sweep --json")
    check("basin", run("basin", "a", "--res", "3", "--max-steps", "3", "-q", "-j", "2", "--json"), "basin --json")
    # The report over the datasets figure-data writes below (most claims then not computed).
    run("figure-data", "fig06", "-o", "rdata")
    check("report", run("report", "--data", "rdata", "-o", "page", "--json"), "report --json")
    # The sidecars of the dataset commands.
    run("simulate", "--steps", "1", "--rate", "50", "-o", "sim.csv")
    sidecar("simulate.sidecar", "sim.csv")
    run("simulate", "--steps", "1", "--rate", "50", "--terrain-sigma", "0.001", "--dfc-gain", "0.5", "-o", "rough.csv")
    sidecar("simulate.sidecar", "rough.csv")
    run("sweep", "--param", "Am", "--from", "1.2", "--to", "1.25", "--step", "0.05", "--foot-radii", "0.5", "-q", "-j", "2", "-o", "sweep.csv")
    sidecar("sweep.sidecar", "sweep.csv")
    run("basin", "a", "--res", "3", "--max-steps", "3", "-q", "-j", "2", "-o", "basin.csv")
    sidecar("basin.sidecar", "basin.csv")
    for i in range(2):
        run("basin", "a", "--res", "3", "--max-steps", "3", "-q", "--shard", "%d/2" % i, "-o", "bpart%d.csv" % i)
        sidecar("basin.sidecar", "bpart%d.csv" % i)
    run("basin-merge", "bpart0.csv", "bpart1.csv", "-o", "bmerged.csv")
    sidecar("basin.sidecar", "bmerged.csv")
    run("video", "--steps", "1", "--fps", "10", "--size", "64x36", "-q", "-o", "v.mp4", "--keep-data", "v.csv")
    sidecar("video-data.sidecar", "v.csv")
    run("figure-data", "fig06", "-o", "data")
    sidecar("dataset-sidecar", "data/fig06.csv")
    with open(os.path.join(work, "data", "fig06.timing.json")) as f:
        check("timing", f.read(), "data/fig06.timing.json")
    with open(os.path.join(work, "mfpt.timing.json")) as f:
        check("timing", f.read(), "mfpt -o mfpt.csv: mfpt.timing.json")
    for f in failures:
        print("FAIL:", f)
    print("%d outputs validated against %d schemas" % (len(checked), len({n for _, n in checked})))
    unused = set(schemas) - {n for _, n in checked} - {"common"}
    if unused:
        print("FAIL: schemas no output was checked against:", sorted(unused))
    subprocess.run(["rm", "-rf", work])
    sys.exit(1 if failures or unused else 0)


if __name__ == "__main__":
    main()
