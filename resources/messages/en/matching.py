"""English: finding a point measured on one plate on the other (§13, core/match_*.py,
app/cli_match.py)."""

MESSAGES: dict[str, str | tuple[str, ...]] = {
    # statuses of one point (core/run/match_book.py)
    "match.matched": "point {point!r} found on plate {to}: σ {su:.2f}, {sv:.2f} px, "
                     "correlation {score:.2f}",
    "match.ambiguous": "point {point!r}: a second place on plate {to} correlates nearly as "
                       "well ({second:.2f} against {score:.2f}, at u {u2:.0f}, v {v2:.0f} px): "
                       "measure it by hand",
    "match.duplicate": "point {point!r} was found on plate {to} at the place of point "
                       "{other!r}: measure both by hand",
    "match.low": "point {point!r}: the best correlation on plate {to} is {score:.2f}, too low "
                 "to trust",
    "match.featureless": "point {point!r}: its neighbourhood on plate {src} is featureless "
                         "(contrast {contrast:.1f} against noise {noise:.1f}): nothing to match",
    "match.part_featureless": "point {point!r}: {share:.0%} of its neighbourhood on plate {src} "
                              "is featureless (sky, water): an edge against it moves unlike the "
                              "surface and is not matched",
    "match.weak": "point {point!r}: least-squares matching on plate {to} is too uncertain "
                  "(σ {sigma:.2f} px): measure it by hand",
    "match.outside": "point {point!r}: where it can be lies outside the scan of plate {to}",
    "match.outside_source": "point {point!r} is too near the edge of the scan of plate {src} "
                            "for a matching window",
    "match.not_converged": "point {point!r}: least-squares matching on plate {to} did not "
                           "converge",
    "match.inconsistent": "point {point!r}: matched back from plate {to} it lands {back:.2f} px "
                          "from where it was measured: not trusted",
    "match.left_region": "point {point!r}: least-squares matching on plate {to} left the "
                         "search region",
    "match.no_region": "point {point!r}: nowhere to search on plate {to}: the stations are not "
                       "given and it has no λ, β at {to}",
    # the book as a whole
    "match.no_scan": "plate {station} has no scan (give scan_{station}): nothing to match on",
    "match.no_interior": "plate {station} has no interior orientation (interior_{station}): "
                         "its pixels cannot be used",
    "match.not_oriented": "image {station} is not oriented ({why}): no search region",
    "match.no_points": "no points on image {station}",
    "match.nothing": "no point is measured on one plate and not on the other: nothing to match",
    "match.output": "-o {path}: the book is written as .csv or as a project (.phototheo)",
    "match.summary": "{matched} of {total} points matched",
    "match.filled": "{n} points written to {path}",
}
