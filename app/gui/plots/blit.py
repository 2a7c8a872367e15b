"""Repainting a plot after an edit by blitting.

A full matplotlib draw of two axes costs some 35 ms here however little is on them: the ticks,
titles and labels. After an edit only the data change, so the frame (axes, ticks, titles) is kept
as a bitmap and only the data are drawn over it — whenever the frame is what it was. Any full draw
(a new frame, a resize, the navigation toolbar's pan or zoom) takes the bitmap anew.

The data are matplotlib's "animated" artists for this: a full draw leaves them out, which is what
makes the bitmap a clean frame; ``static()`` puts them back for saving a file.
"""

from __future__ import annotations

from contextlib import contextmanager


def data_artists(figure) -> list:
    """(axes, artists by zorder) of everything the plot functions add to their axes."""
    out = []
    for ax in figure.axes:
        artists = [*ax.collections, *ax.patches, *ax.texts, *ax.lines, *ax.images]
        if ax.get_legend() is not None:
            artists.append(ax.get_legend())
        out.append((ax, sorted(artists, key=lambda a: a.get_zorder())))
    return out


def frame_key(figure, canvas) -> tuple:
    """What the frame bitmap depends on; a plot with another key needs a full draw."""
    key = [canvas.width(), canvas.height(), canvas.device_pixel_ratio]
    suptitle = getattr(figure, "_suptitle", None)
    key.append(suptitle.get_text() if suptitle is not None else None)
    supx = getattr(figure, "_supxlabel", None)
    key.append(supx.get_text() if supx is not None else None)
    for ax in figure.axes:
        xt, yt = ax.get_xticks(), ax.get_yticks()
        # the tick labels as they will be drawn: set_*ticklabels installs a formatter whose
        # strings are results (the angles tab writes α = … there), not a function of the limits
        xl = tuple(ax.xaxis.get_major_formatter().format_ticks(xt))
        yl = tuple(ax.yaxis.get_major_formatter().format_ticks(yt))
        key.append((ax.get_title(), ax.get_xlabel(), ax.get_ylabel(), ax.get_xlim(),
                    ax.get_ylim(), tuple(xt), tuple(yt), xl, yl,
                    tuple(ax.get_position().bounds), ax.axison, ax.get_aspect()))
    return tuple(key)


class Blitter:
    """Paints ``canvas``'s figure after a plot function drew on it, blitting when it can."""

    def __init__(self, canvas):
        self.canvas = canvas
        self.background = None
        self.key = None
        self.blits = 0  # how many repaints were blits (for tests and benchmarks)
        canvas.mpl_connect("draw_event", self._on_draw)

    def show(self) -> None:
        figure = self.canvas.figure
        artists = data_artists(figure)
        for _ax, group in artists:
            for artist in group:
                artist.set_animated(True)
        if self.background is not None and frame_key(figure, self.canvas) == self.key:
            self.canvas.restore_region(self.background)
            self._draw(artists)
            self.canvas.blit(figure.bbox)
            self.blits += 1
        else:
            self.background = None
            self.canvas.draw_idle()

    def _on_draw(self, _event) -> None:
        figure = self.canvas.figure
        artists = data_artists(figure)
        if not any(a.get_animated() for _ax, group in artists for a in group):
            self.background = None  # a static draw (a saved file): no clean frame to keep
            return
        self.background = self.canvas.copy_from_bbox(figure.bbox)
        self.key = frame_key(figure, self.canvas)
        self._draw(artists)

    @staticmethod
    def _draw(artists) -> None:
        for ax, group in artists:
            for artist in group:
                if artist.get_visible():
                    ax.draw_artist(artist)

    @contextmanager
    def static(self):
        """The data as ordinary artists, for as long as a file is saved (animated ones are not)."""
        artists = [a for _ax, group in data_artists(self.canvas.figure) for a in group]
        was = [a.get_animated() for a in artists]
        for a in artists:
            a.set_animated(False)
        try:
            yield
        finally:
            for a, animated in zip(artists, was, strict=True):
                a.set_animated(animated)
