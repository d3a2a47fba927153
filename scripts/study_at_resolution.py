#!/usr/bin/env python3
"""Copies a study file for `make validate`: base made absolute, output folder set, and (coarse)
the solid and fluid spacings of the validation resolution added to its `set` block."""
import os
import sys

import yaml


def main(src, dst, out_dir, resolution):
    with open(src) as f:
        study = yaml.safe_load(f)
    study["base"] = os.path.abspath(os.path.join(os.path.dirname(src), study["base"]))
    study["dir"] = out_dir
    if resolution != "full":
        study.setdefault("set", {})
        if "solid.h" not in study.get("vary", {}):
            study["set"]["solid.h"] = "0.06 mm"
        study["set"]["fluid.grid.h"] = "0.1 mm"
    with open(dst, "w") as f:
        yaml.safe_dump(study, f, sort_keys=False)


if __name__ == "__main__":
    main(*sys.argv[1:5])
