"""Small faceted walls for the facet-edge checks, written as ASCII STL, and the overlap of a sphere
with such a wall computed independently of LIGGGHTS (exact point-triangle distances).

faceted_cylinder: the inside of a pipe of radius R meshed like erodem's generated walls - n_around
flat facets whose corners lie on the circle (a chordal facetisation), each facet split into two
triangles per axial segment. The corner angles are theta_k = -90 deg + k 360/n_around, so the
bottom line (y = 0, z = -R) is a valley edge between two facets and x = 0 on it a vertex.
"""
import math

import numpy as np


def write_stl(path, triangles, name="wall"):
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for t in triangles:
            a, b, c = (np.asarray(p, float) for p in t)
            n = np.cross(b - a, c - a)
            n /= np.linalg.norm(n)
            f.write("  facet normal %.17g %.17g %.17g\n    outer loop\n" % tuple(n))
            for p in (a, b, c):
                f.write("      vertex %.17g %.17g %.17g\n" % tuple(p))
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def corner_angle(k, n_around):
    return -0.5 * math.pi + 2.0 * math.pi * k / n_around


def faceted_cylinder(radius, n_around, x_nodes):
    """Triangles (3x3 arrays) of the faceted cylinder, axis along x, corners at x_nodes."""
    tris = []
    for k in range(n_around):
        t0, t1 = corner_angle(k, n_around), corner_angle(k + 1, n_around)
        for x0, x1 in zip(x_nodes[:-1], x_nodes[1:]):
            p00 = (x0, radius * math.cos(t0), radius * math.sin(t0))
            p10 = (x1, radius * math.cos(t0), radius * math.sin(t0))
            p11 = (x1, radius * math.cos(t1), radius * math.sin(t1))
            p01 = (x0, radius * math.cos(t1), radius * math.sin(t1))
            tris.append(np.array([p00, p10, p11]))
            tris.append(np.array([p00, p11, p01]))
    return tris


def corner_walls(size):
    """A genuine 90-degree concave corner: floor z = 0 (x >= 0) and wall x = 0 (z >= 0), two
    triangles each, size x size, spanning y in [-size/2, size/2]."""
    h = 0.5 * size
    floor = [((0, -h, 0), (size, -h, 0), (size, h, 0)), ((0, -h, 0), (size, h, 0), (0, h, 0))]
    wall = [((0, -h, 0), (0, h, 0), (0, h, size)), ((0, -h, 0), (0, h, size), (0, -h, size))]
    return [np.array(t, float) for t in floor + wall]


def point_triangle_distance(p, tri):
    """Distance from point p to the closed triangle tri (3x3): the minimum over the face (if the
    projection falls inside) and the three edges."""
    a, b, c = tri
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n)
    q = p - np.dot(p - a, n) * n  # projection onto the plane
    inside = all(np.dot(np.cross(v1 - v0, q - v0), n) >= 0.0
                 for v0, v1 in ((a, b), (b, c), (c, a)))
    if inside:
        return abs(np.dot(p - a, n))
    best = math.inf
    for v0, v1 in ((a, b), (b, c), (c, a)):
        e = v1 - v0
        s = min(1.0, max(0.0, np.dot(p - v0, e) / np.dot(e, e)))
        best = min(best, np.linalg.norm(p - (v0 + s * e)))
    return best


def overlap(points, radius, triangles):
    """Overlap r - (distance to the wall) of spheres at points [n,3] with the triangle wall
    (only triangles whose bounding sphere comes within 1 mm of a point are measured)."""
    points = np.asarray(points, float)
    near = []
    for t in triangles:
        c = t.mean(axis=0)
        reach = np.linalg.norm(t - c, axis=1).max() + radius + 1e-3
        if np.min(np.linalg.norm(points - c, axis=1)) < reach:
            near.append(t)
    return np.array([radius - min(point_triangle_distance(p, t) for t in near) for p in points])
