#!/usr/bin/python3
"""Block with a boss and a rib: a box L x W x H, on its top a round boss (radius rb, height
hb) centred at (BOSS_X * L, 0) and a straight rib (thickness tr, height hr < hb) running from
the boss along +x to END_GAP short of the block's edge. Closed solid, genus 0; every edge is
sharp (box, boss and rib meet at right angles).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "bossrib"
BOSS_X, END_GAP = -0.2, 6.0
MARGIN = 2.0


def landmarks(p):
    L, W, H, rb, hb, tr, hr = (p[k] for k in ("L", "W", "H", "rb", "hb", "tr", "hr"))
    bx, xe = BOSS_X * L, L / 2 - END_GAP
    lm = {}
    for sx in (-1, 1):
        for sy in (-1, 1):
            for z, zn in ((0.0, "bottom"), (H, "top")):
                lm["corner%s%s_%s" % ("-+"[sx > 0], "-+"[sy > 0], zn)] = [sx * L / 2, sy * W / 2, z]
    for a in (90, 180, 270):  # off the rib
        lm["boss_foot_%03d" % a] = parts.ring(rb, a, H, bx)
        lm["boss_top_%03d" % a] = parts.ring(rb, a, H + hb, bx)
    lm["boss_centre"] = [bx, 0.0, H + hb]
    for sy, sn in ((1, "l"), (-1, "r")):
        y = sy * tr / 2
        lm["rib_end_top_%s" % sn] = [xe, y, H + hr]
        lm["rib_end_foot_%s" % sn] = [xe, y, H]
        lm["rib_mid_top_%s" % sn] = [(bx + rb + xe) / 2, y, H + hr]
        lm["rib_mid_foot_%s" % sn] = [(bx + rb + xe) / 2, y, H]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    L, W, H, rb, hb, tr, hr = (p[k] for k in ("L", "W", "H", "rb", "hb", "tr", "hr"))
    bx, xe = BOSS_X * L, L / 2 - END_GAP
    parts.need(rb + MARGIN < W / 2 and bx - rb > -L / 2 + MARGIN and bx + rb + MARGIN < xe and tr + MARGIN < rb
               and hr + MARGIN < hb, "boss_rib", p)
    block = occ.addBox(-L / 2, -W / 2, 0, L, W, H)
    boss = occ.addCylinder(bx, 0, H, 0, 0, hb, rb)
    rib = occ.addBox(bx, -tr / 2, H, xe - bx, tr, hr)
    part, _ = occ.fuse([(3, block)], [(3, boss), (3, rib)])
    parts.finish(gmsh, part, "boss_rib", coarse, 2.0, 12.0)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
