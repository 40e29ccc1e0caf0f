# Lesson 4's figure: the Fresnel reflectance F of unpolarised light against the angle of
# incidence, for both directions of crossing between air (1) and glass (1.5), with the critical
# angle of glass into air marked. F is computed here with gnuplot's own functions, in the cosine
# form that lessons/04-refraction/README.md derives. From the repository's root:
#
#     gnuplot scripts/figures/fresnel.gp
#
# writes lessons/04-refraction/fresnel.png.
set terminal pngcairo size 720,420 font "sans,11"
set output "lessons/04-refraction/fresnel.png"

deg = pi / 180.0
# Snell: the squared sine of the angle of refraction; above 1, total internal reflection.
sin2sq(a, n1, n2) = (n1 / n2)**2 * sin(a * deg)**2
rs(c1, c2, n1, n2) = (n1 * c1 - n2 * c2) / (n1 * c1 + n2 * c2)
rp(c1, c2, n1, n2) = (n1 * c2 - n2 * c1) / (n1 * c2 + n2 * c1)
F_of(c1, c2, n1, n2) = 0.5 * (rs(c1, c2, n1, n2)**2 + rp(c1, c2, n1, n2)**2)
F(a, n1, n2) = sin2sq(a, n1, n2) > 1 ? 1 : F_of(cos(a * deg), sqrt(1 - sin2sq(a, n1, n2)), n1, n2)

critical = asin(1.0 / 1.5) / deg

set title "Fresnel reflectance of unpolarised light, air (1) and glass (1.5)"
set xlabel "angle of incidence a1 (degrees)"
set ylabel "reflected share F"
set xrange [0:90]
set yrange [0:1.05]
set xtics 0, 10, 90
set ytics 0, 0.1, 1
set grid
set key at 38, 0.8 right box opaque
set samples 2000
set arrow from critical, 0 to critical, 1.05 nohead dashtype 2 linecolor rgb "#555555"
set label sprintf("critical angle %.1f°", critical) at critical + 1, 0.55 textcolor rgb "#555555"
set label "total internal reflection: F = 1" at critical + 4, 0.95 textcolor rgb "#c0392b"
set label "4 % head on" at 2, 0.09

plot F(x, 1.0, 1.5) title "air into glass" with lines linewidth 2 linecolor rgb "#2471a3", \
     F(x, 1.5, 1.0) title "glass into air" with lines linewidth 2 linecolor rgb "#c0392b"
