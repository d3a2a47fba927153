"""Puts the shockfrac Python package (python/shockfrac) on sys.path for the scripts: the folder
$SHOCKFRAC_PYTHONPATH names first, then whatever PYTHONPATH gives, then ../python beside this
folder (where the source tree, the build tree's share/shockfrac and an installation have it)."""
import os
import sys

_beside = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
if os.environ.get("SHOCKFRAC_PYTHONPATH"):
    sys.path.insert(0, os.environ["SHOCKFRAC_PYTHONPATH"])
if _beside not in sys.path:
    sys.path.append(_beside)
