# The plot of the side-by-side benchmark (bench/run.sh compare). Call as
#   gnuplot -e "dir='bench/results'" bench/compare.gp
# Reads dir/compare_best.csv (program,triangles,trace_s,wall_s,cpu_s,peak_rss_mb: the bunny on
# its mirror floor at each size, the best round of each program) and writes dir/compare.png.
if (!exists("dir")) dir = 'bench/results'
set datafile separator ","
set terminal pngcairo size 1200,400 font "Sans,10"
set output dir.'/compare.png'
set grid
set key top left
set logscale x
set xlabel "triangles"
sel(a) = sprintf("< awk -F, '$1==\"%s\"' %s/compare_best.csv", a, dir)
set style line 1 lc rgb "#c0392b" lw 2 pt 7 ps 0.9
set style line 2 lc rgb "#2471a3" lw 2 pt 5 ps 0.9
set style line 3 lc rgb "#17a589" lw 2 pt 9 ps 1.0
set multiplot layout 1,3 title "The bunny on a mirror floor, 800x600, one thread: raystep, POV-Ray 3.7 (+Q8), Tachyon 0.99"
set logscale y
set ylabel "seconds"
set title "whole process, wall"
plot sel('raystep') using 2:4 with linespoints ls 1 title "raystep", \
     sel('povray') using 2:4 with linespoints ls 2 title "POV-Ray", \
     sel('tachyon') using 2:4 with linespoints ls 3 title "Tachyon"
set title "tracing alone (as each program reports it)"
plot sel('raystep') using 2:3 with linespoints ls 1 title "raystep", \
     sel('povray') using 2:3 with linespoints ls 2 title "POV-Ray", \
     sel('tachyon') using 2:3 with linespoints ls 3 title "Tachyon"
set ylabel "MB"
set title "peak memory (resident set)"
plot sel('raystep') using 2:6 with linespoints ls 1 title "raystep", \
     sel('povray') using 2:6 with linespoints ls 2 title "POV-Ray", \
     sel('tachyon') using 2:6 with linespoints ls 3 title "Tachyon"
unset multiplot
