#!/usr/bin/python3
"""L-bracket family: two legs of thickness t and width W (along y) at a right angle, the
horizontal leg A long, the vertical leg B high (outer sizes), the bend rounded inside with
radius ri and outside with ri + t (a bent sheet), and two round holes of radius rh through
each leg, at HOLE_AT of the leg's free length from the bend and a quarter of W from each
side. Closed solid, genus 4. The fillets meet the legs tangentially, so the bend carries no
sharp curve; the sharp curves are the legs' end edges, the outline of the two sides and the
hole circles.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "lbracket"
HOLE_AT = 0.55
MARGIN = 2.0


def _hole_centres(p):
    A, B, W, t, ri = (p[k] for k in ("A", "B", "W", "t", "ri"))
    bend = t + ri  # where the flat part of each leg starts
    x = bend + HOLE_AT * (A - bend)
    z = bend + HOLE_AT * (B - bend)
    return [("h", x, y) for y in (W / 4, 3 * W / 4)] + [("v", z, y) for y in (W / 4, 3 * W / 4)]


def landmarks(p):
    A, B, W, t, ri, rh = (p[k] for k in ("A", "B", "W", "t", "ri", "rh"))
    lm = {}
    for y, yn in ((0.0, "front"), (W, "back")):
        lm["hend_bottom_%s" % yn] = [A, y, 0.0]
        lm["hend_top_%s" % yn] = [A, y, t]
        lm["vend_out_%s" % yn] = [0.0, y, B]
        lm["vend_in_%s" % yn] = [t, y, B]
        ro = ri + t  # middle of the outer and inner bend arcs (centre (ro, ro) in xz)
        lm["bend_out_%s" % yn] = [ro - ro * 0.70710678, y, ro - ro * 0.70710678]
        lm["bend_in_%s" % yn] = [ro - ri * 0.70710678, y, ro - ri * 0.70710678]
    for i, (leg, s, y) in enumerate(_hole_centres(p)):
        for a in (0, 90, 180, 270):
            for side, d in (("in", t), ("out", 0.0)):
                c = parts.ring(rh, a, 0)
                if leg == "h":  # hole along z at x = s: "out" is the bottom face z = 0
                    lm["hole%d_%s_%03d" % (i + 1, side, a)] = [s + c[0], y + c[1], d]
                else:  # hole along x at z = s: "out" is the outer face x = 0
                    lm["hole%d_%s_%03d" % (i + 1, side, a)] = [d, y + c[1], s + c[0]]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    A, B, W, t, ri, rh = (p[k] for k in ("A", "B", "W", "t", "ri", "rh"))
    bend = t + ri
    # every hole in the flat part of its leg, clear of the bend, the leg's end and the sides
    ok = rh + MARGIN < W / 4
    for leg, s, _ in _hole_centres(p):
        ok = ok and bend + rh + MARGIN < s and s + rh + MARGIN < (A if leg == "h" else B)
    parts.need(ok, "l_bracket", p)
    hleg = occ.addBox(0, 0, 0, A, W, t)
    vleg = occ.addBox(0, 0, 0, t, W, B)
    body, _ = occ.fuse([(3, hleg)], [(3, vleg)])
    occ.synchronize()
    body = parts.one_solid(body, "l_bracket")
    def along_y(x, z):  # the straight edge across the width at (x, z)
        return lambda q: (abs(q[:, 0] - x).max() < 1e-6 and abs(q[:, 2] - z).max() < 1e-6
                          and q[:, 1].max() - q[:, 1].min() > W / 2)

    inner, outer = parts.curves_near(gmsh, along_y(t, t)), parts.curves_near(gmsh, along_y(0, 0))
    if len(inner) != 1 or len(outer) != 1:
        raise RuntimeError("l_bracket: bend edges not found (%d inner, %d outer)" % (len(inner), len(outer)))
    body = parts.one_solid(occ.fillet([body[0][1]], inner, [ri]), "l_bracket inner fillet")
    occ.synchronize()
    outer = parts.curves_near(gmsh, along_y(0, 0))
    body = parts.one_solid(occ.fillet([body[0][1]], outer, [ri + t]), "l_bracket outer fillet")
    tools = []
    for leg, s, y in _hole_centres(p):
        if leg == "h":
            tools.append((3, occ.addCylinder(s, y, -1, 0, 0, t + 2, rh)))
        else:
            tools.append((3, occ.addCylinder(-1, y, s, t + 2, 0, 0, rh)))
    part, _ = occ.cut(body, tools)
    parts.finish(gmsh, part, "l_bracket", coarse, 1.8, 9.0)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
