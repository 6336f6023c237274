"""Every "seed NNN" a reader sees names its paper, and its link lands on an entry of docs/bibliography.md."""
import pathlib
import re

from studies.citations import SEEDS, cite

DOCS = pathlib.Path(__file__).resolve().parents[2] / "docs"


def test_cite_names_the_paper_beside_the_seed():
    assert cite("like seed 001 Fig. 9") == "like Moliner et al. 2019, seed 001 Fig. 9"
    assert cite("seed 000 Eq. 2; seed 003 Eq. 5") == "Rong & Zhan 2010, seed 000 Eq. 2; Vila et al., seed 003 Eq. 5"
    assert cite("seed 002 Fig. 3", "bibliography.md") == \
        "Chem. Eng. Trans. 2017, [seed 002](bibliography.md#seed-002) Fig. 3"
    assert cite("seed-reported data, seed 0011") == "seed-reported data, seed 0011"


def test_every_seed_has_its_anchor_and_its_paper_in_the_bibliography():
    text = (DOCS / "bibliography.md").read_text()
    for number, short in SEEDS.items():
        row = next(line for line in text.splitlines() if f'<a id="seed-{number}"></a>' in line)
        assert f"cited as {short} |" in row, (number, short)


def test_seed_links_in_the_docs_land_on_an_anchor():
    anchors = set(re.findall(r'<a id="([^"]+)"></a>', (DOCS / "bibliography.md").read_text()))
    for page in [DOCS.parent / "README.md", *DOCS.rglob("*.md")]:
        for target in re.findall(r"bibliography\.md#([\w-]+)\)", page.read_text()):
            assert target in anchors, (page, target)
