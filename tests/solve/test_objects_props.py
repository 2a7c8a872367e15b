"""Properties: any typed station keys give stations or named problems, never an exception; exact
image coordinates of any point in front of both cameras intersect back to that point."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from core.book.stations import KEYS, parse_stations
from core.photo import intersect as ix
from core.photo.geometry import rotation

TEXT = st.text(alphabet="0123456789 .,-+eE;nafx\u2212", max_size=30)


@settings(max_examples=300, deadline=None)
@given(keys=st.dictionaries(st.sampled_from(KEYS), TEXT, max_size=6),
       azimuth=st.one_of(st.none(), st.floats(0, 360)))
def test_any_typed_station_keys_give_stations_or_named_problems(keys, azimuth):
    stations, problems = parse_stations(keys, azimuth)
    for p in problems:
        assert p.column in KEYS and p.message
    if stations is not None:
        assert not problems
        assert np.isfinite(stations.L).all() and np.isfinite(stations.R).all()
        assert stations.base > 0


@settings(max_examples=200, deadline=None)
@given(alpha=st.floats(0, 2 * math.pi), omega=st.floats(-0.1, 0.1),
       kappa=st.floats(-0.05, 0.05), skew=st.floats(-0.2, 0.2),
       base=st.floats(20, 500), depth=st.floats(100, 4000), side=st.floats(-0.3, 0.3),
       height=st.floats(-0.15, 0.15))
def test_exact_image_coordinates_intersect_back(alpha, omega, kappa, skew, base, depth, side,
                                                height):
    # L at the origin, R along the base azimuth α + 90°, the point in front at the given depth
    sl = np.zeros(3)
    sr = base * np.array([math.sin(alpha + math.pi / 2), math.cos(alpha + math.pi / 2), 0.0])
    ahead = np.array([math.sin(alpha + side), math.cos(alpha + side), height])
    p = sr / 2 + ahead * depth
    ml, mr = rotation(alpha, omega, kappa), rotation(alpha + skew, -omega, -kappa)
    xl, zl, dl = ix.project(ml, 190.0, sl, p[None])
    xr, zr, dr = ix.project(mr, 190.0, sr, p[None])
    if not (dl[0] > 0 and dr[0] > 0):
        return  # behind a camera: not this property's case
    res = ix.intersect(sl, ml, 190.0, sr, mr, 190.0, np.array([[xl[0], zl[0], xr[0], zr[0]]]))
    if res.gamma_deg[0] < ix.MIN_ANGLE_DEG:
        assert res.status[0] == ix.PARALLEL and np.isnan(res.p[0]).all()
        return
    assert res.status[0] == ix.OK
    assert np.abs(res.p[0] - p).max() < 1e-6 * depth
