#!/usr/bin/env bash
# Benchmark of the volume mesher: meshes the same closed surface with advfront and, when they
# are installed, Netgen (python3-netgen, its volume mesher on the given surface), gmsh -3
# (Delaunay and HXT) and tetgen -pq1.2Y, all keeping the input surface, and prints one table:
# nodes, tetrahedra, wall and CPU time, tetrahedra per CPU second, peak memory, minimum and 1st percentile
# of the per-cell minimum dihedral angle, share of cells under 10 degrees, mean and minimum
# radius ratio (3 r_in / R_circ). One core each (OMP_NUM_THREADS=1).
#
#   pipelines/bench_mesh.sh BUILD_DIR INPUT [advfront options...]
# INPUT is a wing.h5 (tunnel mode; the closed tunnel surface advfront meshes is exported and
# given to the others) or a closed surface .mesh.  Example:
#   pipelines/bench_mesh.sh build wing.h5 --resolution coarse
# INPUT --wings runs the tables of docs/mesh.md: FX-35 and F-Wing TDT, wingmesh coarse with
# advfront coarse and wingmesh fine with advfront production (one table each):
#   pipelines/bench_mesh.sh build --wings
set -euo pipefail
build=${1:?usage: bench_mesh.sh BUILD_DIR INPUT|--wings [advfront options]}
input=${2:?usage: bench_mesh.sh BUILD_DIR INPUT|--wings [advfront options]}
shift 2
if [[ "$input" == "--wings" ]]; then
  src=$(cd "$(dirname "$0")/.." && pwd)
  wings=$(mktemp -d)
  trap 'rm -rf "$wings"' EXIT
  for wing in fx35-tdt fwing-tdt; do
    for pair in "coarse coarse" "fine production"; do
      read -r surf res <<< "$pair"
      "$build/bin/wingmesh" "$src/data/wings/$wing.toml" --resolution "$surf" -q -o "$wings/$wing-$surf.h5"
      echo "== $wing: wingmesh --resolution $surf, advfront --resolution $res"
      "$0" "$build" "$wings/$wing-$surf.h5" --resolution "$res" "$@" || echo "(benchmark of $wing $res failed)"
    done
  done
  exit 0
fi
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
results="$work/results.txt"
: > "$results"

timed() {  # timed NAME CMD...: runs CMD, appends "NAME wall_s peak_kb user_s sys_s" to $work/times
  local name=$1; shift
  if /usr/bin/time -f "%e %M %U %S" -o "$work/time.$name" "$@" > "$work/log.$name" 2>&1; then
    echo "$name $(cat "$work/time.$name")" >> "$work/times"
  else
    echo "$name failed (see below)"; tail -3 "$work/log.$name"
  fi
}

# advfront
if [[ "$input" == *.h5 ]]; then
  timed advfront "$build/bin/advfront" "$input" -o "$work/mesh.h5" --export-surface "$work/surface.mesh" -q "$@"
  surface="$work/surface.mesh"
else
  surface="$input"
  timed advfront "$build/bin/advfront" --surface "$input" -o "$work/mesh.h5" -q "$@"
fi
[[ -f "$surface" ]] || { echo "no surface to give the other meshers"; exit 1; }

# Netgen: its volume mesher on the given surface triangulation (no surface remeshing).
if $py -c "import netgen.meshing" 2>/dev/null; then
  cat > "$work/netgen_run.py" <<'PY'
import sys, numpy as np
import netgen.meshing as nm
src, out = sys.argv[1], sys.argv[2]
tok = open(src).read().split()
i = 0; pts = []; tris = []
while i < len(tok):
    t = tok[i].lower()
    if t == "vertices":
        n = int(tok[i+1]); i += 2
        pts = [tuple(map(float, tok[i+4*k:i+4*k+3])) for k in range(n)]; i += 4*n
    elif t == "triangles":
        n = int(tok[i+1]); i += 2
        tris = [tuple(int(tok[i+4*k+j]) for j in range(3)) for k in range(n)]; i += 4*n
    else:
        i += 1
m = nm.Mesh(dim=3)
ids = [m.Add(nm.MeshPoint(nm.Pnt(*p))) for p in pts]
fd = m.Add(nm.FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
for a, b, c in tris:  # MEDIT file: outward normals, as Netgen's surface elements with domin = 1
    m.Add(nm.Element2D(fd, [ids[a-1], ids[b-1], ids[c-1]]))
m.GenerateVolumeMesh()
P = np.array([[p[0], p[1], p[2]] for p in m.Points()])
T = np.array([[v.nr - 1 for v in e.vertices] for e in m.Elements3D()], dtype=np.int64)
np.savez(out, nodes=P, tets=T)
PY
  timed netgen $py "$work/netgen_run.py" "$surface" "$work/netgen.npz"
fi

# gmsh -3 on the discrete surface (Delaunay = 1, HXT = 10).
if command -v gmsh > /dev/null; then
  for alg in 1 10; do
    name=gmsh-delaunay; [[ $alg == 10 ]] && name=gmsh-hxt
    cat > "$work/$name.geo" <<GEO
Merge "$surface";
Surface Loop(1) = Surface{:};
Volume(1) = {1};
Mesh.Algorithm3D = $alg;
Mesh.Optimize = 1;
General.NumThreads = 1;
GEO
    timed $name gmsh "$work/$name.geo" -3 -format mesh -o "$work/$name.mesh"
  done
fi

# tetgen: -p keeps the surface, -q1.2 quality, -Y no boundary Steiner points.
if command -v tetgen > /dev/null; then
  cp "$surface" "$work/tg.mesh"
  timed tetgen tetgen -pq1.2YQ "$work/tg.mesh"
fi

cat > "$work/quality.py" <<'PY'
import sys, numpy as np
def read(name, work):
    if name == "advfront":
        import h5py
        with h5py.File(f"{work}/mesh.h5", "r") as f:
            return f["nodes"][...], f["tets"][...].astype(np.int64)
    if name == "netgen":
        d = np.load(f"{work}/netgen.npz"); return d["nodes"], d["tets"]
    if name == "tetgen":
        n = np.loadtxt(f"{work}/tg.1.node", comments="#", skiprows=1)
        e = np.loadtxt(f"{work}/tg.1.ele", comments="#", skiprows=1, dtype=np.int64)
        base = int(n[0, 0])
        return n[:, 1:4], e[:, 1:5] - base
    tok = open(f"{work}/{name}.mesh").read().split()
    i = 0; P = T = None
    while i < len(tok):
        t = tok[i].lower()
        if t == "vertices":
            k = int(tok[i+1]); P = np.array(tok[i+2:i+2+4*k], float).reshape(k, 4)[:, :3]; i += 2+4*k
        elif t == "tetrahedra":
            k = int(tok[i+1]); T = np.array(tok[i+2:i+2+5*k], np.int64).reshape(k, 5)[:, :4] - 1; i += 2+5*k
        else: i += 1
    return P, T
def metrics(P, T):
    a, b, c, d = (P[T[:, k]] for k in range(4))
    faces = [(b, c, d), (a, d, c), (a, b, d), (a, c, b)]  # outward for positive tets, opposite vertex 0..3
    n = [np.cross(q - p, r - p) for p, q, r in faces]
    vol = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0
    if np.any(vol < 0): T = T.copy(); n = [-x for x in n]; vol = np.abs(vol)  # other orientation convention
    ang = []
    for i in range(4):
        for j in range(i + 1, 4):
            cs = np.einsum("ij,ij->i", n[i], n[j]) / (np.linalg.norm(n[i], axis=1) * np.linalg.norm(n[j], axis=1))
            ang.append(np.pi - np.arccos(np.clip(cs, -1, 1)))
    mind = np.degrees(np.min(ang, axis=0))
    area = sum(0.5 * np.linalg.norm(x, axis=1) for x in n)
    u, v, w = b - a, c - a, d - a
    det = np.einsum("ij,ij->i", u, np.cross(v, w))
    cc = (np.sum(u*u, 1)[:, None] * np.cross(v, w) + np.sum(v*v, 1)[:, None] * np.cross(w, u) + np.sum(w*w, 1)[:, None] * np.cross(u, v)) / (2 * det[:, None])
    R = np.linalg.norm(cc, axis=1); r = 3 * vol / area
    rr = 3 * r / R
    return len(P), len(T), mind.min(), np.percentile(mind, 1), 100 * np.mean(mind < 10), rr.mean(), rr.min()
work = sys.argv[1]
# CPU s (user + system) beside wall s: on a machine shared with other jobs the wall time of a
# one-core run is inflated by waiting, the CPU time much less.
print(f"{'mesher':15s} {'nodes':>8s} {'tets':>9s} {'wall s':>7s} {'CPU s':>7s} {'tets/s':>9s} {'peak MB':>8s} {'min dih':>8s} {'p1 dih':>7s} {'<10deg %':>9s} {'mean rr':>8s} {'min rr':>7s}")
for line in open(f"{work}/times"):
    name, wall, kb, user, system = line.split()
    cpu = float(user) + float(system)
    try:
        P, T = read(name, work)
        nn, nt, mn, p1, under, mrr, minrr = metrics(np.asarray(P, float), np.asarray(T))
    except Exception as e:
        print(f"{name:15s} could not read its mesh: {e}"); continue
    wall = float(wall)
    print(f"{name:15s} {nn:8d} {nt:9d} {wall:7.2f} {cpu:7.2f} {nt / max(cpu, 1e-9):9.0f} {float(kb) / 1024:8.0f} {mn:8.2f} {p1:7.2f} {under:9.3f} {mrr:8.3f} {minrr:7.3f}")
PY
$py "$work/quality.py" "$work"
