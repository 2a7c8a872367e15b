"""core.base.table.Table keeps the meaning of the DataFrame operations the results use: each is
checked against pandas doing the same on the same cells (pandas is the oracle here)."""

import numpy as np
import pandas as pd
import pytest

from core.base.table import Column, Table, concat


def _cells():
    return {"point": ["1", "A 2", "Щ3", ""], "x": ["1.5", "-2,25", "", "7"],
            "use": [True, False, True, True]}


def _same(t: Table, f: pd.DataFrame) -> None:
    assert t.columns == [str(c) for c in f.columns] and len(t) == len(f)
    assert t.to_dict("records") == f.to_dict("records")
    assert t.to_dict("list") == f.to_dict("list")


def test_reading_cells_as_pandas_does():
    t, f = Table(_cells()), pd.DataFrame(_cells())
    _same(t, f)
    assert t.shape == f.shape and "x" in t and "nope" not in t and list(t) == list(f)
    for r in range(len(f)):
        for j, c in enumerate(f.columns):
            assert t.at[r, c] == f.at[r, c] and t.iat[r, j] == f.iat[r, j]
            assert t[c].iat[r] == f[c].iat[r] and t[c][r] == f[c][r]
    assert t["use"].to_numpy().dtype == bool and t["x"].to_numpy().dtype == object
    assert t["point"].tolist() == f["point"].tolist()
    assert (~t["use"]).tolist() == (~f["use"]).tolist()
    assert t["use"].any() and not t["use"].all()


def test_writing_cells_changes_only_that_table():
    t = Table(_cells())
    c = t.copy()
    t.at[1, "x"] = "9"
    t.iat[2, 0] = "B"
    t["use"].iat[0] = False
    assert t.at[1, "x"] == "9" and t.at[2, "point"] == "B" and t.at[0, "use"] is False
    assert c.to_dict("list") == _cells()  # the copy is deep
    t.at[0, "E"] = "100.0"  # a new column, as pandas makes one (empty text, not NaN, here)
    assert t["E"].tolist() == ["100.0", "", "", ""]


@pytest.mark.parametrize("rows", [slice(1, 3), slice(0, 0), slice(2, None), [3, 0], []])
def test_rows_taken_are_numbered_again_from_zero(rows):
    t, f = Table(_cells()), pd.DataFrame(_cells())
    if isinstance(rows, slice):
        got, want = t.iloc[rows], f.iloc[rows].reset_index(drop=True)
    else:
        got, want = t.take(rows), f.iloc[rows].reset_index(drop=True)
    _same(got, want)
    assert list(got.index) == list(range(len(want)))


def test_a_mask_selects_rows_and_a_wrong_one_is_refused():
    t, f = Table(_cells()), pd.DataFrame(_cells())
    _same(t[t["use"].to_numpy()], f[f["use"]].reset_index(drop=True))
    with pytest.raises(KeyError):
        t[np.array([True, False])]


def test_concat_without_and_insert_as_pandas():
    t, f = Table(_cells()), pd.DataFrame(_cells())
    blank = {"point": ["", ""], "x": ["", ""], "use": [True, True]}
    both = concat([t.iloc[:1], Table(blank), t.iloc[1:]])
    want = pd.concat([f.iloc[:1], pd.DataFrame(blank), f.iloc[1:]], ignore_index=True)
    _same(both, want)
    _same(t.without(range(1, 3)), f.drop(index=range(1, 3)).reset_index(drop=True))
    t.insert(0, "station", "L")
    f.insert(0, "station", "L")
    _same(t, f)


def test_concat_keeps_number_columns_as_arrays():
    a = Table({"point": np.array(["1"], dtype=object), "v": np.array([1.5])})
    b = Table({"point": np.array(["2"], dtype=object), "v": np.array([np.nan])})
    out = concat([a, b])
    assert isinstance(out["v"].to_numpy(), np.ndarray) and out["v"].to_numpy().dtype == float
    assert out["v"].to_numpy()[0] == 1.5 and np.isnan(out["v"].to_numpy()[1])
    assert out["point"].tolist() == ["1", "2"]


def test_append_by_order_or_by_name():
    t = Table(_cells())
    t.append(["5", "0.5", False])
    t.append({"point": "6", "use": True})
    assert len(t) == 6 and t.row(4) == {"point": "5", "x": "0.5", "use": False}
    assert t.row(5) == {"point": "6", "x": "", "use": True}
    with pytest.raises(ValueError, match="3 columns"):
        t.append(["7"])


def test_a_column_of_the_wrong_length_is_refused():
    t = Table(_cells())
    with pytest.raises(ValueError, match="3 values for a table of 4 rows"):
        t["x"] = ["1", "2", "3"]
    t["x"] = "0"  # one value fills the column, as pandas
    assert t["x"].tolist() == ["0"] * 4
    with pytest.raises(ValueError):
        Table({"a": [1, 2], "b": [1]})


def test_frames_round_trip_with_their_types():
    t = Table(_cells())
    f = t.to_frame()
    assert f["use"].dtype == bool and f["point"].dtype == object
    back = Table(f)
    assert back.equals(t) and back["use"].tolist() == [True, False, True, True]
    assert all(type(v) is bool for v in back["use"])
    numbers = Table({"v": np.array([1.0, np.nan]), "k": np.array([1, 2])})
    assert numbers.to_frame()["v"].dtype == float and Table(numbers.to_frame()).equals(numbers)
    assert not numbers.equals(Table({"v": np.array([1.0, 2.0]), "k": np.array([1, 2])}))


def test_text_columns_stay_as_typed():
    """A file's odd value (a number from a spreadsheet, None) is kept as it was: pandas 3 would
    infer a str column and refuse them."""
    t = Table({"point": ["1", 2, None]})
    t.at[0, "point"] = 3.5
    assert t["point"].tolist() == [3.5, 2, None]
    assert Column(["a"], "c").astype(str).tolist() == ["a"]


def test_a_comparison_is_one_per_cell_as_a_series():
    t, f = Table(_cells()), pd.DataFrame(_cells())
    assert (t["point"] == "1").tolist() == (f["point"] == "1").tolist()
    assert (t["point"] != "1").tolist() == (f["point"] != "1").tolist()
    _same(t[t["use"] == True], f[f["use"] == True].reset_index(drop=True))  # noqa: E712


def test_a_row_outside_the_table_is_refused_not_counted_from_the_end():
    t = Table(_cells())
    for bad in (-1, 4):
        with pytest.raises(KeyError):
            t.at[bad, "x"]
        with pytest.raises(KeyError):
            t.iat[bad, 0] = "x"
    assert t.to_dict("list") == _cells()


def test_a_number_column_one_table_lacks_is_nan_there_as_in_pandas():
    a = Table({"point": np.array(["1"], dtype=object), "u0": np.array([2.5])})
    b = Table({"point": np.array(["2"], dtype=object)})
    got = concat([a, b])["u0"].to_numpy()
    want = pd.concat([a.to_frame(), b.to_frame()], ignore_index=True)["u0"].to_numpy()
    assert got.dtype == float and got[0] == 2.5 and np.isnan(got[1]) and np.isnan(want[1])
