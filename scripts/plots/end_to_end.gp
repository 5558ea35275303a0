# End-to-end: cumulative packets over time (Fig. 11), bytes per MAV (Fig. 13), delay CDF (Fig. 14).
set datafile separator ','
set terminal svg size 900,500 dynamic font 'sans,11'
set grid
set key outside right
cases = 'olsr-1 olsr-100 aodv-1 aodv-100'
set output outdir.'/e2e-timeseries.svg'
set xlabel 'time (s)'; set ylabel 'packets (cumulative)'
plot for [c in cases] outdir.'/'.c.'-timeseries.csv' using 1:4 with lines title c.' sent', \
     for [c in cases] outdir.'/'.c.'-timeseries.csv' using 1:5 with lines dashtype 2 title c.' received'
set output outdir.'/e2e-overhead.svg'
set xlabel 'MAV'; set ylabel 'bytes transmitted'
set style data histograms; set style histogram rowstacked; set style fill solid 0.8 border -1; set boxwidth 0.8
set multiplot layout 1,4
do for [c in cases] {
  set title c
  plot outdir.'/'.c.'-overhead.csv' using 2:xtic(1) title 'data', '' using 3 title 'routing'
}
unset multiplot
unset style data
set style data lines
set output outdir.'/e2e-delay-cdf.svg'
set xlabel 'end-to-end delay (s)'; set ylabel 'CDF (lost = infinite)'; set logscale x; set yrange [0:1]
plot for [c in cases] outdir.'/'.c.'-delay_cdf.csv' using 1:2 with steps title c
