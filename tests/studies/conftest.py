"""The tests of studies/, laid out as its subpackages; the shared builders (synthetic_bed.py,
finished_run.py) sit here and are importable from every subfolder."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
