# Node-to-node: packets received (share of sent) versus distance and versus mean RSS, per model and rate.
set datafile separator ','
set terminal svg size 900,500 dynamic font 'sans,11'
set key outside right
set grid
set yrange [0:1.05]
set ylabel 'packets received / sent'
models = system("tail -n +2 ".datafile." | cut -d, -f1 | sort -u | tr '\n' ' '")
rates = '1 2 5.5 11'
set output outdir.'/link-distance.svg'
set xlabel '3-D distance (m)'
plot for [m in models] for [r in rates] datafile using ((strcol(1) eq m && strcol(2) eq r) ? $4 : 1/0):8 \
  with linespoints title m.' '.r.' Mb/s'
set output outdir.'/link-rss.svg'
set xlabel 'mean RSS (dBm)'
plot for [m in models] for [r in rates] datafile using ((strcol(1) eq m && strcol(2) eq r) ? $5 : 1/0):8 \
  with linespoints title m.' '.r.' Mb/s'
