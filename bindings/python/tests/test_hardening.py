"""Issue 17 in Python: a document with two members of one name is refused in every reader (Python's
json took the last, cJSON the first, so one champion file replayed on two bodies)."""
import pytest

import neatbiped as nb


def test_duplicate_members_refused(tmp_path, root):
    text = open("%s/data/champions/v6/male-p50.json" % root).read()
    two_bodies = text.replace('"morph":', '"morph": "female-p50", "morph":', 1)
    p = tmp_path / "two-bodies.json"
    p.write_text(two_bodies)
    with pytest.raises(nb.ParseError, match='two-bodies.json: provenance: duplicate member "morph"'):
        nb.load_champion(str(p))
    with pytest.raises(nb.ParseError, match='provenance: duplicate member "morph"'):
        nb.Genome.from_json(two_bodies)
    with pytest.raises(nb.ParseError, match='neat: duplicate member "pop_size"'):
        nb.NeatConfig.from_json('{"neat": {"pop_size": 10, "pop_size": 20}}')
    with pytest.raises(nb.ParseError, match='duplicate member "duration_s"'):
        nb.TrialConfig.from_json('{"trial": {"duration_s": 1, "duration_s": 2}}')
    with pytest.raises(nb.ParseError, match='duplicate member "k_d"'):
        nb.TrialConfig.from_recorded(text.replace('"k_d":1', '"k_d":1,"k_d":2', 1))
    # the file as shipped loads
    assert nb.load_champion("%s/data/champions/v6/male-p50.json" % root).morph.name == "male-p50"
