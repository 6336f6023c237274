"""docs/your-own-bed.md stays true: its scene is complete and valid for both models, and its CSV is
a valid profile file."""
import pathlib
import re

from studies.analysis import experiment
from studies.scene.scene import load_scene

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "your-own-bed.md"


def _block(lang):
    return re.search(rf"```{lang}\n(.*?)```", DOC.read_text(), re.S).group(1)


def test_the_scene_of_the_page_is_valid(tmp_path):
    path = tmp_path / "my-bed.toml"
    path.write_text(_block("toml"))
    scene = load_scene(str(path), [], models=["tfm", "dem"])
    assert scene.name == "my-bed" and scene.geometry.base == "flat"


def test_the_csv_of_the_page_is_a_profile(tmp_path):
    text = re.search(r"```\n(# source: my lab.*?)```", DOC.read_text(), re.S).group(1)
    path = tmp_path / "my-vz-3cm.csv"
    path.write_text(text)
    data = experiment.load(str(path))
    (profile,) = data.profiles
    assert profile.axis == "x" and profile.quantity == "v_z" and len(profile.values) == 4
