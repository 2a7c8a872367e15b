"""A field book's combined adjustment (§14): what it observes, as a ``core.solve.combined.Network``.

``network(fb, observations, separate)`` collects every observation of the book (x, z of both
images, the λ, β typed at each station — never those computed from coordinates, which would count
the coordinates twice — and the control coordinates), decides which points are unknowns and
starts them and the angles from the separate solution. Points that cannot be unknowns (on one
image only without directions) are listed with the reason, never silently dropped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from core.base.errors import FieldBookError
from core.base.messages import Msg, msg
from core.base.vocab import RHO, STATIONS, Model
from core.book.book_points import Prepared, new_point_xz, prepare
from core.book.stations import EARTH_RADIUS, Stations
from core.photo import intersect as ix
from core.photo.geometry import rotation
from core.photo.interior import InteriorError
from core.solve import combined as c
from core.solve.objects import _angles

if TYPE_CHECKING:
    from core.book.fieldbook import FieldBook, Observations
    from core.solve.solver import Solution


@dataclass
class Book:
    """The network and where each of its observations came from."""

    net: c.Network
    prep: Prepared
    #: per image observation k: (station, row of ``Observations``) or (station, −1) for a new
    #: point read from its table row
    img_rows: list[tuple[str, int]] = field(default_factory=list)
    dir_rows: list[tuple[str, int]] = field(default_factory=list)
    left_out: list[Msg] = field(default_factory=list)  # points that are not unknowns, and why


@dataclass
class _Seen:
    image: dict = field(default_factory=dict)  # station → (x, z, obs row)
    direction: dict = field(default_factory=dict)  # station → (λ, β rad, obs row)


def _free(model: str) -> np.ndarray:
    """(6, u): the model's unknowns onto α, ω, κ of L and R."""
    if model == Model.GENERAL:
        return np.eye(6)
    if model == Model.CONVERGENT:
        return np.eye(6)[:, [0, 3]]
    return (np.eye(6)[:, 0] + np.eye(6)[:, 3])[:, None]  # uniform: one α for both


def _collect(fb: FieldBook, obs: dict[str, Observations], prep: Prepared) -> dict[str, _Seen]:
    seen: dict[str, _Seen] = {}
    for st in STATIONS:
        o = obs.get(st)
        computed = prep.computed.get(st, {})
        if o is not None:
            for i in range(len(o)):
                if not o.use[i]:
                    continue
                s = seen.setdefault(str(o.point[i]), _Seen())
                if o.measured[i]:
                    s.image[st] = (float(o.x[i]), float(o.z[i]), i)
                if int(o.rows[i]) not in computed:
                    s.direction[st] = (math.radians(o.lam[i]), math.radians(o.beta[i]), i)
        table = prep.tables.get(st)
        interior = o.interior if o is not None else None
        for i in sorted(prep.new_rows.get(st, ())):
            try:
                x, z = new_point_xz(table, i, interior)  # type: ignore[arg-type]
            except (ValueError, InteriorError):
                continue  # its problem is in the solution's skipped list already
            s = seen.setdefault(str(table.get(i, "point")).strip(), _Seen())  # type: ignore[union-attr]
            s.image.setdefault(st, (x, z, -1))
    return seen


def _ray(st: str, s: _Seen, m: dict, f: dict) -> np.ndarray:
    """The object-frame direction of a point from ``st``: its λ, β, else its image ray."""
    if st in s.direction:
        lam, beta = s.direction[st][:2]
        return np.array([math.sin(lam), math.cos(lam), math.tan(beta)])
    x, z = s.image[st][:2]
    return np.array([x, f[st], z]) @ m[st]


def network(fb: FieldBook, obs: dict[str, Observations], separate: Solution) -> Book:
    """The combined adjustment of ``fb`` started from ``separate``; raises ``FieldBookError``
    (one line, naming the point) when it cannot be set up."""
    prep = prepare(fb)
    st_ = prep.stations
    settings = fb.settings
    if st_ is None:
        raise FieldBookError(msg("combined.no_stations"))
    if settings.sigma_dir_arcsec <= 0:
        raise FieldBookError(msg("combined.sigma_dir"))
    for s in STATIONS:
        r = separate.images.get(s)
        if r is None or not r.success:
            raise FieldBookError(msg("combined.not_oriented", station=s,
                                     why=r.message if r is not None else msg("combined.no_image")))
    img = separate.images
    theta0 = np.concatenate([_angles(img[s], separate.frame, separate.base_azimuth)
                             for s in STATIONS])
    m = {s: rotation(*theta0[3 * i:3 * i + 3]) for i, s in enumerate(STATIONS)}
    f = {s: img[s].f for s in STATIONS}
    sigma_enh = settings.sigma_enh_m
    seen = _collect(fb, obs, prep)
    names, kind, ray_st, fixed, p0, left_out = [], [], [], [], [], []
    for name, sn in seen.items():
        stations = set(sn.image) | set(sn.direction)
        coords = prep.coords.get(name)
        if coords is not None or len(stations) == 2:
            kind.append(c.XYZ)
            ray_st.append(0)
            fixed.append(coords is not None and sigma_enh == 0)
            p0.append(np.asarray(coords, float) if coords is not None else None)
        elif len(sn.image) == 1 and len(sn.direction) == 1:
            (st,) = stations
            kind.append(c.RAY)
            ray_st.append(STATIONS.index(st))
            fixed.append(False)
            lam, beta = sn.direction[st][:2]
            p0.append(np.array([lam, beta, 0.0]))
        else:
            (st,) = stations
            code = "combined.one_image" if sn.image else "combined.directions_only"
            left_out.append(msg(code, point=name, station=st))
            continue
        names.append(name)
    if not names:
        raise FieldBookError(msg("combined.nothing"))
    todo = [j for j, v in enumerate(p0) if v is None]
    if todo:
        for j, q in zip(todo, _start([names[j] for j in todo], [seen[names[j]] for j in todo],
                                     st_, m, f), strict=True):
            p0[j] = q
    index = {n: j for j, n in enumerate(names)}
    book = Book(c.Network(  # observations are filled in below
        np.array([st_.L, st_.R]), np.array([f["L"], f["R"]]), theta0, _free(separate.model),
        np.array(names, dtype=object), np.array(kind), np.array(ray_st), np.array(fixed, bool),
        np.array(p0, float).reshape(-1, 3), *(np.zeros(0, int),) * 2, *(np.zeros(0),) * 2,
        *(np.zeros(0, int),) * 2, *(np.zeros(0),) * 2, np.zeros(0, int), np.zeros((0, 3)),
        np.array([settings.sigma_xz_um / 1000.0, settings.sigma_dir_arcsec / RHO,
                  sigma_enh if sigma_enh > 0 else 1.0]),
        (1.0 - st_.k) / EARTH_RADIUS if st_.curvature else 0.0), prep, left_out=left_out)
    _fill(book, seen, index, prep)
    return book


def _fill(book: Book, seen: dict[str, _Seen], index: dict[str, int], prep: Prepared) -> None:
    img: list[tuple[int, int, float, float]] = []
    drc: list[tuple[int, int, float, float]] = []
    crd: list[tuple[int, np.ndarray]] = []
    for name, j in index.items():
        s = seen[name]
        for i, st in enumerate(STATIONS):
            if st in s.image:
                x, z, row = s.image[st]
                img.append((i, j, x, z))
                book.img_rows.append((st, row))
            if st in s.direction:
                lam, beta, row = s.direction[st]
                drc.append((i, j, lam, beta))
                book.dir_rows.append((st, row))
        coords = prep.coords.get(name)
        if coords is not None and not book.net.fixed[j]:
            crd.append((j, np.asarray(coords, float)))
    net = book.net
    if img:
        net.img_st, net.img_pt = (np.array([r[k] for r in img], int) for k in (0, 1))
        net.img_x, net.img_z = (np.array([r[k] for r in img], float) for k in (2, 3))
    if drc:
        net.dir_st, net.dir_pt = (np.array([r[k] for r in drc], int) for k in (0, 1))
        net.dir_lam, net.dir_beta = (np.array([r[k] for r in drc], float) for k in (2, 3))
    if crd:
        net.crd_pt = np.array([j for j, _ in crd], int)
        net.crd_enh = np.array([v for _, v in crd], float)


def _start(names: list[str], seen: list[_Seen], st_: Stations, m: dict,
           f: dict) -> np.ndarray:
    """E, N, H (k, 3) to start points from: the midpoint of each one's two rays, with c(D) on
    the height; a point whose rays do not meet in front of both stations is named."""
    rl = np.array([_ray("L", s, m, f) for s in seen])
    rr = np.array([_ray("R", s, m, f) for s in seen])
    p, sl, sr = ix.midpoint(st_.L, rl, st_.R, rr)
    gamma = ix.intersection_angle(rl, rr)
    with np.errstate(invalid="ignore"):
        bad = ~(np.isfinite(p).all(1) & (sl > 0) & (sr > 0) & (gamma > 1e-3))
    if bad.any():
        raise FieldBookError(msg("combined.no_start", point=names[int(np.argmax(bad))]))
    d = [np.hypot(*(p - st_[k])[:, :2].T) for k in STATIONS]
    p[:, 2] += (st_.c(d[0]) + st_.c(d[1])) / 2.0
    return p
