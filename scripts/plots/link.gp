# Node-to-node: packets received (share of sent) versus distance and versus mean RSS, per model and rate.
set datafile separator ','
set terminal svg size 900,500 dynamic font 'sans,11'
set key outside right
set grid
set yrange [0:1.05]
set ylabel 'packets received / sent'
# one curve per (model, PHY mode) present: "wifi:1" ... "ns3:11", "ns3:802.15.4"
cases = system("tail -n +2 ".datafile." | cut -d, -f1,2 | sort -u | tr ',' ':' | tr '\n' ' '")
model_of(c) = c[1:strstrt(c, ':') - 1]
mode_of(c) = c[strstrt(c, ':') + 1:]
label(c) = mode_of(c) eq '802.15.4' ? model_of(c).' 802.15.4' : model_of(c).' '.mode_of(c).' Mb/s'
set output outdir.'/link-distance.svg'
set xlabel '3-D distance (m)'
plot for [c in cases] datafile using ((strcol(1).':'.strcol(2) eq c) ? $4 : 1/0):8 with linespoints title label(c)
set output outdir.'/link-rss.svg'
set xlabel 'mean RSS (dBm)'
plot for [c in cases] datafile using ((strcol(1).':'.strcol(2) eq c) ? $5 : 1/0):8 with linespoints title label(c)
