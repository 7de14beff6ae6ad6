"""The movement conflict relations: paper table vs the network's junction foes."""

from __future__ import annotations

from hgrl import conflicts
from hgrl.cli import conflicts as conflicts_cli


def pair(a, b):
    return frozenset((a, b))


def test_paper_table_used_symmetrically():
    rel = conflicts.paper_relation()
    cmap = conflicts.conflict_map(rel, list(conflicts.PAPER_TABLE))
    for m, row in conflicts.PAPER_TABLE.items():
        for other in row:
            assert m in cmap[other]
    # the printed table lists E-S in the row of E-L but not E-L in the row of E-S
    assert "E-L" not in conflicts.PAPER_TABLE["E-S"] and pair("E-L", "E-S") in rel
    assert len(rel) == 17


def test_derived_relation_of_intersection_I_against_the_paper(build):
    derived = conflicts.derived_relation(build("I").net_file)
    paper = conflicts.paper_relation()
    only_paper, only_derived = conflicts.differences(paper, derived)
    # The one difference: the paper pairs E-L with E-S, the left turn and the through movement
    # of the same approach. Their dedicated lanes run side by side and their paths in the box
    # never cross (SUMO marks them as no foes); the entry is most likely a misprint of S-L in
    # that row, which the S-L row lists anyway.
    assert only_paper == {pair("E-L", "E-S")}
    # Nothing else: each movement has its own exit lane, so there are no merging conflicts,
    # and right turns conflict with nothing, as the paper assumes.
    assert only_derived == set()
    assert not any(m.endswith("-R") for p in derived for m in p)


def test_derived_relation_of_the_T(build):
    derived = conflicts.derived_relation(build("II").net_file)
    # E-L crosses W-S and S-L; S-L crosses W-S; right turns and E-S conflict with nothing.
    assert derived == {pair("E-L", "W-S"), pair("E-L", "S-L"), pair("S-L", "W-S")}


def test_cli_prints_both_relations_and_the_difference(capsys, scenario_dir):
    assert conflicts_cli.main(["--intersection", "I", "--out-dir", str(scenario_dir)]) == 0
    out = capsys.readouterr().out
    assert "Paper Table 1" in out and "Derived from the junction foes" in out
    assert "In the paper table only (1):\n  E-L x E-S" in out
    assert conflicts_cli.main(["--intersection", "II", "--out-dir", str(scenario_dir)]) == 0
    out = capsys.readouterr().out
    assert "E-L | S-L, W-S" in out


def test_cli_rejects_an_unknown_intersection(capsys):
    assert conflicts_cli.main(["--intersection", "III"]) == 2
    assert "unknown intersection 'III'" in capsys.readouterr().err
