"""Which paper each "seed NNN" of the code is, for the text a user reads (docs/bibliography.md).

The code and its docstrings refer to the project's four source papers as "seed 000" to "seed 003".
What reaches a reader (figure captions, `spoutbed effects`, `spoutbed check`, the generated
docs/effects.md) names the paper beside the seed: "Moliner et al. 2019, seed 001 Fig. 9"; in
markdown the seed is a link to its entry in docs/bibliography.md.
"""
import re

SEEDS = {"000": "Rong & Zhan 2010", "001": "Moliner et al. 2019", "002": "Chem. Eng. Trans. 2017",
         "003": "Vila et al."}
"""Author and year of each seed as docs/bibliography.md lists it (seed 002's authors and seed 003's
year are not recorded in the project)."""

_SEED = re.compile(r"\b([Ss]eed) (\d{3})\b")


def cite(text: str, link: str = "") -> str:
    """`text` with each "seed NNN" preceded by its paper; with `link` (the path of
    docs/bibliography.md from the page the text goes to) the seed is a markdown link to its entry."""
    def named(m):
        word, number = m.group(1), m.group(2)
        seed = f"[{word} {number}]({link}#seed-{number})" if link else f"{word} {number}"
        return f"{SEEDS[number]}, {seed}" if number in SEEDS else seed
    return _SEED.sub(named, text)
