# Lesson 2's figure: a triangle in the ray's frame, seen from +Z. The ray is the +Z axis,
# so it pierces the XY plane at the origin O; the triangle's vertices, transformed into the
# frame and projected on that plane, are A', B', C'. Each edge function e_PQ = Px Qy - Py Qx is
# twice the signed area of the sub-triangle O P Q: all three of one sign (or 0) means O is
# inside. The numbers are computed here, by gnuplot, from the vertices below. From the
# repository's root:
#
#     gnuplot scripts/figures/triangle_frame.gp
#
# writes lessons/02-local-frames/triangle-frame.png.
set terminal pngcairo size 720,560 font "sans,11" enhanced
set output "lessons/02-local-frames/triangle-frame.png"

# The vertices in the frame (x, y), counter-clockwise around O.
ax = -1.1; ay = -0.7
bx =  1.3; by = -0.5
cx =  0.2; cy =  1.2
e(px, py, qx, qy) = px * qy - py * qx
e_ab = e(ax, ay, bx, by)
e_bc = e(bx, by, cx, cy)
e_ca = e(cx, cy, ax, ay)

set title "A triangle in the ray frame: the ray runs along +Z (towards you) through O" font "sans,12"
set xlabel "x (first row of the frame)"
set ylabel "y (second row)"
set size ratio -1
set xrange [-1.8:2.0]
set yrange [-1.3:1.7]
set xzeroaxis lt -1 lc rgb "#999999"
set yzeroaxis lt -1 lc rgb "#999999"
set grid lc rgb "#eeeeee"
unset key

# The three sub-triangles O A'B', O B'C', O C'A': their areas are e_AB / 2, e_BC / 2, e_CA / 2.
set object 1 polygon from 0,0 to ax,ay to bx,by to 0,0 fs solid 0.35 noborder fc rgb "#f0a040"
set object 2 polygon from 0,0 to bx,by to cx,cy to 0,0 fs solid 0.35 noborder fc rgb "#40a0a0"
set object 3 polygon from 0,0 to cx,cy to ax,ay to 0,0 fs solid 0.35 noborder fc rgb "#9a6ab0"
# The triangle's edges, with arrows in the order A' -> B' -> C' -> A'.
set arrow 1 from ax,ay to bx,by lw 2 lc rgb "black" head filled size 0.08,20
set arrow 2 from bx,by to cx,cy lw 2 lc rgb "black" head filled size 0.08,20
set arrow 3 from cx,cy to ax,ay lw 2 lc rgb "black" head filled size 0.08,20
# From O to the vertices: the sides of the sub-triangles.
set arrow 4 from 0,0 to ax,ay nohead dt 2 lc rgb "#555555"
set arrow 5 from 0,0 to bx,by nohead dt 2 lc rgb "#555555"
set arrow 6 from 0,0 to cx,cy nohead dt 2 lc rgb "#555555"

set label 1 "A'" at ax - 0.15, ay - 0.1 font "sans,13"
set label 2 "B'" at bx + 0.06, by - 0.1 font "sans,13"
set label 3 "C'" at cx + 0.06, cy + 0.06 font "sans,13"
set label 4 "O (the ray)" at 0.07, -0.12
set object 4 circle at 0,0 size 0.045 fs solid 1.0 fc rgb "black" front

set label 5 sprintf("e_{AB} = A'_x B'_y - A'_y B'_x = %.2f", e_ab) at (ax + bx) / 3 - 0.6, (ay + by) / 3 - 0.05 font "sans,10"
set label 6 sprintf("e_{BC} = %.2f", e_bc) at (bx + cx) / 3 + 0.05, (by + cy) / 3 + 0.05 font "sans,10"
set label 7 sprintf("e_{CA} = %.2f", e_ca) at (cx + ax) / 3 - 0.55, (cy + ay) / 3 + 0.1 font "sans,10"
set label 8 sprintf("all three > 0: O is inside, counter-clockwise.  N'_z = e_{AB} + e_{BC} + e_{CA} = %.2f", e_ab + e_bc + e_ca) at -1.7, -1.12 font "sans,10"
set label 9 "Seen from its other side the triangle is clockwise: all three < 0, a hit too." at -1.7, 1.55 font "sans,10"
set label 10 "O on an edge: that edge function is exactly 0, and counts as inside (the tie rule)." at -1.7, 1.4 font "sans,10"

plot NaN
