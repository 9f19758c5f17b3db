"""Unit tests of the scatter-diagram reader: layout, normalisation, located errors."""

from pathlib import Path

import numpy as np
import pytest

from stabilizer.errors import InputError
from stabilizer.io.scatter import read_scatter
from stabilizer.waves.spectra import ScatterDiagram
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "scatter_north_atlantic_sample.csv"


def write(tmp_path, text, name="s.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_example_reads_and_normalises():
    hs, tp, P = read_scatter(EXAMPLE)
    np.testing.assert_array_equal(hs, [1, 2, 3, 4, 6])
    np.testing.assert_array_equal(tp, [7, 9, 11, 13])
    assert P.shape == (5, 4) and P.sum() == pytest.approx(1.0, abs=1e-15)
    assert P[0, 0] == pytest.approx(0.10, abs=1e-15)  # the example's cells already sum to one


def test_counts_normalise_like_probabilities_and_empty_cells_are_zero(tmp_path):
    counts = write(tmp_path, "Hs \\ Tp,8,10\n1,30,10\n2,,60\n\n")
    hs, tp, P = read_scatter(counts)
    np.testing.assert_allclose(P, [[0.3, 0.1], [0.0, 0.6]], rtol=0, atol=1e-15)
    short = write(tmp_path, "Hs \\ Tp,8,10\n1,3,1\n2\n", name="short.csv")  # a short row: missing cells are zero
    np.testing.assert_allclose(read_scatter(short)[2], [[0.75, 0.25], [0.0, 0.0]], rtol=0, atol=1e-15)


def test_from_table_keeps_the_occupied_cells():
    hs, tp, P = read_scatter(EXAMPLE)
    scatter = ScatterDiagram.from_table("jonswap", hs, tp, P, gamma=2.0)
    assert len(scatter.seaways) == int((P > 0).sum()) == 17
    assert sum(scatter.probabilities) == pytest.approx(1.0, abs=1e-14)
    first = scatter.seaways[0]
    assert (first.spectrum, first.hs, first.tp, first.gamma) == ("jonswap", 1.0, 7.0, 2.0)


def test_every_problem_is_located(tmp_path):
    bad = write(tmp_path, "Hs \\ Tp,8,ten,-3\n1,0.1,0.2,0.1\nx,0.1,0.1,0.1\n2,-0.1,0.1,0.1,0.5\n")
    with pytest.raises(InputError) as info:
        read_scatter(bad)
    lines = str(info.value).splitlines()
    assert all(line.startswith(str(bad)) for line in lines)
    text = "\n".join(lines)
    assert "row 1, column 'column 3': value 'ten'" in text  # a period that is not a number
    assert "row 1, column 'column 4': value '-3': a peak period Tp from 1 to 60 s" in text
    assert "row 3, column 'column 1': value 'x'" in text  # a height that is not a number
    assert "row 4, column 'column 2': value '-0.1': a probability or count from 0 to 10¹²" in text
    assert "row 4: the row has 4 probabilities but the header has 3 periods" in text
    assert len(lines) == 5


@pytest.mark.parametrize("text, words", [
    ("Hs \\ Tp,8,10\n", "needs a header of Tp values and at least one row"),
    ("Hs \\ Tp,8,10\n1,0,0\n2,,\n", "probabilities are all zero"),
    ("Hs \\ Tp,8,10\n0,0.5,0.5\n", "a wave height Hs above 0 and at most 30 m"),
])
def test_degenerate_tables(tmp_path, text, words):
    with pytest.raises(InputError, match=words):
        read_scatter(write(tmp_path, text))
