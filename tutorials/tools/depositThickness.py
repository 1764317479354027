"""The thickness of a deposit on a slope from its profile h(x) in columns of one width: one
definition for the DEM's deposits (validation/nonLocal/deposit/dem.py) and the continuum's
(tests/openfoam/cases/slopeDeposit/checkDeposit)."""


def thickness_measures(h, width, d):
    """h: the thickness of each column in order along the slope; width: a column's width; d: the
    grain diameter (all in one unit). The deposit covers the columns from the first to the last with
    h > d/2; its thickness is the mean of h over the middle third of them (n // 3 columns dropped at
    each end: the body, away from the front and the tail), and the largest running mean over 10 d.
    Returns None without such a column, else {first, last, extent, thickness_middle_third,
    thickness_running_10d} (first, last: column indices)."""
    covered = [i for i, hi in enumerate(h) if hi > 0.5 * d]
    if not covered:
        return None
    first, last = covered[0], covered[-1]
    n = last - first + 1
    middle = h[first + n // 3: last + 1 - n // 3]
    body = h[first:last + 1]
    window = max(1, int(round(10 * d / width)))
    running = max(sum(body[j:j + window]) / len(body[j:j + window]) for j in range(0, max(1, n - window + 1)))
    return {"first": first, "last": last, "extent": n * width,
            "thickness_middle_third": float(sum(middle) / len(middle)), "thickness_running_10d": float(running)}
