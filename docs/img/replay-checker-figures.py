# Illustration for docs/replay-checker.md (not shipped): a scene step with the
# claimed (visibility-graph) paths and the RRT* re-plan; the swept hull.
import json, math, sys

def rect(c, l, w, a):
    t = math.radians(a); u = (math.cos(t), math.sin(t)); v = (-math.sin(t), math.cos(t))
    return [(c[0] + sx*l/2*u[0] + sy*w/2*v[0], c[1] + sx*l/2*u[1] + sy*w/2*v[1]) for sx, sy in ((-1,-1),(1,-1),(1,1),(-1,1))]
PIECES = {"I": [(0,0),(4,0),(4,1),(0,1)], "O": [(0,0),(2,0),(2,2),(0,2)],
  "T": [(0,0),(3,0),(3,1),(2,1),(2,2),(1,2),(1,1),(0,1)], "S": [(0,0),(2,0),(2,1),(3,1),(3,2),(1,2),(1,1),(0,1)],
  "Z": [(1,0),(3,0),(3,1),(2,1),(2,2),(0,2),(0,1),(1,1)], "L": [(0,0),(3,0),(3,2),(2,2),(2,1),(0,1)],
  "J": [(0,0),(3,0),(3,1),(1,1),(1,2),(0,2)]}
def piece(k, c, cell, a):
    o = PIECES[k]; mx = max(p[0] for p in o)/2; my = max(p[1] for p in o)/2; t = math.radians(a)
    return [(c[0] + cell*((x-mx)*math.cos(t) - (y-my)*math.sin(t)), c[1] + cell*((x-mx)*math.sin(t) + (y-my)*math.cos(t))) for x, y in o]
def shape(o):
    if "polygon" in o: return o["polygon"]
    if "rectangle" in o: r = o["rectangle"]; return rect(r["center"], r["size"][0], r["size"][1], r.get("angle", 0))
    p = o["piece"]; return piece(p["kind"], p["center"], p["cell"], p.get("angle", 0))

def scene_svg(scene, plan, report, k, out):
    ws = scene["workspace"]; W = max(p[0] for p in ws); H = max(p[1] for p in ws); S = 700 / max(W, H)
    T = lambda p: (p[0]*S + 10, (H - p[1])*S + 10)
    pts = lambda poly: " ".join("%.1f,%.1f" % T(p) for p in poly)
    g = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (W*S+20, H*S+60), '<rect width="100%" height="100%" fill="white"/>']
    g.append('<polygon points="%s" fill="#f7f7f7" stroke="black" stroke-width="2"/>' % pts(ws))
    for e in scene["exits"]:
        a, b = T(e["from"]), T(e["to"]); g.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#2a2" stroke-width="6"/>' % (*a, *b))
    for o in scene.get("obstacles", []): g.append('<polygon points="%s" fill="#555"/>' % pts(o["polygon"]))
    done = {s["object"] for s in plan["steps"][:k]}; cur = plan["steps"][k]["object"]
    for o in scene["objects"]:
        fill = "#e8e8e8" if o["name"] in done else ("#f4a340" if o["name"] == cur else "#9bb7d4")
        g.append('<polygon points="%s" fill="%s" stroke="#333" stroke-width="0.8"/>' % (pts(shape(o)), fill))
    st = plan["steps"][k]; row = report["steps"][k]
    for path, col, dash in ((st["path_in"] + st["path_out"][1:], "#1f4fbf", ""), (row["rrt_path_in"] + row["rrt_path_out"][1:], "#d62728", ' stroke-dasharray="8,5"')):
        g.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="2.5"%s/>' % (pts(path), col, dash))
    b = T(st["base"]); g.append('<circle cx="%.1f" cy="%.1f" r="%.1f" fill="none" stroke="#1f4fbf"/>' % (*b, scene["robot"]["radius"]*S))
    g.append('<text x="10" y="%d" font-family="sans-serif" font-size="14">step %d (%s): claimed %.1f (blue, visibility graph), RRT* %.1f (red dashed, +%.2f%%)</text>' % (H*S+35, k, cur, row["replay_length"], row["rrt_cost"], 100*row["rel_diff"]))
    g.append('</svg>'); open(out, "w").write("\n".join(g))

def hull(ps):
    ps = sorted(set(ps))
    def half(pp):
        h = []
        for p in pp:
            while len(h) >= 2 and (h[-1][0]-h[-2][0])*(p[1]-h[-2][1]) - (h[-1][1]-h[-2][1])*(p[0]-h[-2][0]) <= 0: h.pop()
            h.append(p)
        return h
    lo, up = half(ps), half(ps[::-1]); return lo[:-1] + up[:-1]

def hull_svg(out):
    L, Wd = 58, 38; p0, p1 = (60, 60), (150, 95); t0, t1 = 0.15, 0.15 + math.pi/8
    corners = [(sx*L/2, sy*Wd/2) for sx, sy in ((-1,-1),(1,-1),(1,1),(-1,1))]
    rot = lambda q, t: (q[0]*math.cos(t) - q[1]*math.sin(t), q[0]*math.sin(t) + q[1]*math.cos(t))
    d = t1 - t0; K = []
    for q in corners: K += [rot(q, t0), rot(q, t1), tuple(c/math.cos(d/2) for c in rot(q, t0 + d/2))]
    Hh = hull([(k[0]+p[0], k[1]+p[1]) for k in K for p in (p0, p1)])
    S = 3.2; T = lambda p: (p[0]*S + 20, (140 - p[1])*S); pts = lambda poly: " ".join("%.1f,%.1f" % T(p) for p in poly)
    g = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (260*S, 150*S), '<rect width="100%" height="100%" fill="white"/>']
    g.append('<polygon points="%s" fill="#fde3c8" stroke="#d2691e" stroke-width="2"/>' % pts(Hh))
    for i in range(9):
        s = i/8; c = (p0[0] + s*(p1[0]-p0[0]), p0[1] + s*(p1[1]-p0[1])); t = t0 + s*d
        g.append('<polygon points="%s" fill="none" stroke="%s" stroke-width="%s"/>' % (pts([(c[0]+rot(q,t)[0], c[1]+rot(q,t)[1]) for q in corners]), "#1f4fbf" if i in (0, 8) else "#8899bb", "2.5" if i in (0, 8) else "0.8"))
    for q in corners:
        for p in (p0, p1):
            tp = rot(q, t0 + d/2); tp = (tp[0]/math.cos(d/2) + p[0], tp[1]/math.cos(d/2) + p[1]); x, y = T(tp)
            g.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="#d62728"/>' % (x, y))
    g.append('<text x="20" y="%d" font-family="sans-serif" font-size="15">motion (p0, t0) to (p1, t0 + pi/8): every placement (thin) lies in the orange hull; red = tangent intersections</text>' % (145*S))
    g.append('</svg>'); open(out, "w").write("\n".join(g))

if __name__ == "__main__":
    if sys.argv[1] == "hull": hull_svg(sys.argv[2])
    else: scene_svg(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), json.load(open(sys.argv[3])), int(sys.argv[4]), sys.argv[5])
