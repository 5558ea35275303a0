# End-to-end: cumulative packets over time (Fig. 11), bytes per MAV (Fig. 13), delay CDF (Fig. 14).
# One panel per offered load in the time series (1 and 100 packets/s differ a hundredfold), one per case in
# the overhead figure.
set datafile separator ','
set terminal svg size 1000,560 dynamic font 'sans,11'
set grid
routings = 'olsr aodv'
rates = '1 100'
cases = 'olsr-1 olsr-100 aodv-1 aodv-100'

set output outdir.'/e2e-timeseries.svg'
set multiplot layout 1,2 title 'MAV 1 -> MAV 7: packets sent and received (cumulative)'
set key top left
set xlabel 'time (s)'; set ylabel 'packets'
do for [r in rates] {
  set title (r.' packet/s')
  plot for [p in routings] outdir.'/'.p.'-'.r.'-timeseries.csv' every ::1 using 1:4 with lines lw 2 title p.' sent', \
       for [p in routings] outdir.'/'.p.'-'.r.'-timeseries.csv' every ::1 using 1:5 with lines lw 2 dashtype 2 title p.' received'
}
unset multiplot

set output outdir.'/e2e-overhead.svg'
set multiplot layout 2,2 title 'Bytes put on the air per MAV (incl. retries and forwarding)'
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border rgb 'black'
set boxwidth 0.7
set key top right
set xlabel 'MAV'; set ylabel 'kB'
set yrange [0:*]
do for [c in cases] {
  set title c
  plot outdir.'/'.c.'-overhead.csv' every ::1 using ($2/1000):xtic(1) title 'data', '' every ::1 using ($3/1000) title 'routing'
}
unset multiplot
unset style data
set style data lines
set yrange [*:*]

set output outdir.'/e2e-delay-cdf.svg'
set title 'End-to-end delay (lost packets count as infinite: each curve ends at its delivery ratio)'
set key top left
set xlabel 'end-to-end delay (s)'; set ylabel 'CDF'; set logscale x; set yrange [0:1]
plot for [c in cases] outdir.'/'.c.'-delay_cdf.csv' every ::1 using 1:2 with steps lw 2 title c

unset logscale x
set output outdir.'/e2e-losses.svg'
set title 'Fate of MAV 1 -> MAV 7 packets (share of those sent; loss reasons from ns-3 drop traces)'
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border rgb 'black'
set boxwidth 0.6
set key outside right noenhanced
set xlabel ''; set ylabel 'share of packets sent'; set yrange [0:1.02]
# delivered green, then not_received retry_limit no_route ttl_expired queue_overflow queue_timeout arp_failed
# in_flight unknown (column order of loss_shares.csv)
colours = '#9467bd #1f77b4 #ff7f0e #8c564b #e377c2 #d62728 #2f2f2f #bcbd22 #7f7f7f'
plot outdir.'/loss_shares.csv' using 2:xtic(1) title columnhead(2) lc rgb '#2ca02c', \
     for [i=3:11] '' using i title columnhead(i) lc rgb word(colours, i - 2)
