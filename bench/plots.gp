# The plots of the three experiments (bench/run.sh experiments). Call as
#   gnuplot -e "dir='bench/results'" bench/plots.gp
# Reads dir/experiment{1,2,3}.csv (columns: accel,x,triangles,build_s,render_s,...) and writes
# dir/experiment{1,2,3}.png.
if (!exists("dir")) dir = 'bench/results'
set datafile separator ","
set terminal pngcairo size 900,420 font "Sans,10"
set grid
set key top left
sel(f, a) = sprintf("< awk -F, '$1==\"%s\"' %s/%s", a, dir, f)
set style line 1 lc rgb "#c0392b" lw 2 pt 7 ps 0.8
set style line 2 lc rgb "#2471a3" lw 2 pt 5 ps 0.8
set style line 3 lc rgb "#17a589" lw 2 pt 9 ps 0.9
set style line 4 lc rgb "#7d3c98" lw 2 pt 13 ps 0.9

# Test 1: sparse small triangles.
set output dir.'/experiment1.png'
set multiplot layout 1,2 title "Test 1: small triangles spread through space (800x600, one thread)"
set logscale x
set logscale y
set xlabel "triangles"
set ylabel "render time, s"
set title "all four (log-log)"
plot sel('experiment1.csv', 'brute') using 3:5 with linespoints ls 1 title "brute force", \
     sel('experiment1.csv', 'spheres_original') using 3:5 with linespoints ls 2 title "sphere tree, original order", \
     sel('experiment1.csv', 'spheres') using 3:5 with linespoints ls 3 title "sphere tree, nearest first", \
     sel('experiment1.csv', 'bvh') using 3:5 with linespoints ls 4 title "SAH BVH"
unset logscale y
set yrange [0:*]
set title "the hierarchies (log x, linear y: log n is a straight line)"
plot sel('experiment1.csv', 'spheres_original') using 3:5 with linespoints ls 2 title "sphere tree, original order", \
     sel('experiment1.csv', 'spheres') using 3:5 with linespoints ls 3 title "sphere tree, nearest first", \
     sel('experiment1.csv', 'bvh') using 3:5 with linespoints ls 4 title "SAH BVH"
unset multiplot
set autoscale y
unset logscale

# Test 2: one 40,000-triangle object, the camera moving away.
set output dir.'/experiment2.png'
set terminal pngcairo size 640,420 font "Sans,10"
set title "Test 2: 40,000 triangles, the camera moving away (800x600)"
set xlabel "share of the image the object covers, %"
set ylabel "render time, s"
set xrange [0:100]
set yrange [0:*]
rows(f, a) = int(system(sprintf("awk -F, '$1==\"%s\"' %s/%s | wc -l", a, dir, f)))
if (rows('experiment2.csv', 'brute_80x60_x100') > 0) {
  set y2tics
  set y2range [0:*]
  set y2label "brute force, s"
  plot sel('experiment2.csv', 'spheres_original') using ($2*100):5 with linespoints ls 2 title "sphere tree, original order", \
       sel('experiment2.csv', 'spheres') using ($2*100):5 with linespoints ls 3 title "sphere tree, nearest first", \
       sel('experiment2.csv', 'bvh') using ($2*100):5 with linespoints ls 4 title "SAH BVH", \
       sel('experiment2.csv', 'brute_80x60_x100') using ($2*100):5 axes x1y2 with linespoints ls 1 title "brute force (right axis)"
  unset y2tics
  unset y2label
} else {
  plot sel('experiment2.csv', 'spheres_original') using ($2*100):5 with linespoints ls 2 title "sphere tree, original order", \
       sel('experiment2.csv', 'spheres') using ($2*100):5 with linespoints ls 3 title "sphere tree, nearest first", \
       sel('experiment2.csv', 'bvh') using ($2*100):5 with linespoints ls 4 title "SAH BVH"
}
set autoscale
set xrange [*:*]

# Test 3: random large triangles, beside test 1.
set output dir.'/experiment3.png'
set terminal pngcairo size 640,420 font "Sans,10"
set title "Test 3: large random triangles (solid) against test 1 (dashed)"
set logscale x
set logscale y
set xlabel "triangles"
set ylabel "render time, s"
set key top left
plot sel('experiment3.csv', 'brute') using 3:5 with linespoints ls 1 title "brute force", \
     sel('experiment3.csv', 'spheres_original') using 3:5 with linespoints ls 2 title "sphere tree, original order", \
     sel('experiment3.csv', 'spheres') using 3:5 with linespoints ls 3 title "sphere tree, nearest first", \
     sel('experiment3.csv', 'bvh') using 3:5 with linespoints ls 4 title "SAH BVH", \
     sel('experiment1.csv', 'spheres_original') using 3:5 with lines ls 2 dt 2 notitle, \
     sel('experiment1.csv', 'bvh') using 3:5 with lines ls 4 dt 2 notitle, \
     sel('experiment1.csv', 'brute') using 3:5 with lines ls 1 dt 2 notitle
