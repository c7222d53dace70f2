"""What counts as a fall in the measurements: the torso centre below the referee's
"not standing" height (protocol.md §8), once per time it goes down."""

FALL_TORSO_Z_M = 0.25
# Up again only 5 cm above the line, so a torso that hovers at it is one fall.
GET_UP_MARGIN_M = 0.05


def count_falls(rows):
    """Falls in rows with t_s and torso_z_m (ground truth or the scene graph), from
    t = 0 (PlayOn) on."""
    falls, down = 0, False
    for r in rows:
        if r["t_s"] < 0:
            continue
        if not down and r["torso_z_m"] < FALL_TORSO_Z_M:
            falls += 1
            down = True
        elif down and r["torso_z_m"] > FALL_TORSO_Z_M + GET_UP_MARGIN_M:
            down = False
    return falls
