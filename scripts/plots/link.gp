# Node-to-node: packets received (share of sent) versus distance and versus mean RSS, per model and rate.
set datafile separator ','
set terminal svg size 900,500 dynamic font 'sans,11'
set key outside right
set grid
set yrange [0:1.05]
set ylabel 'packets received / sent'
# one curve per (model, PHY mode, variant) present: "wifi:1:unicast" ... "ns3:11:broadcast", "ns3:802.15.4:unicast"
cases = system("tail -n +2 ".datafile." | cut -d, -f1,2,3 | sort -u | tr ',' ':' | tr '\n' ' '")
model_of(c) = c[1:strstrt(c, ':') - 1]
rest(c) = c[strstrt(c, ':') + 1:]
mode_of(c) = rest(c)[1:strstrt(rest(c), ':') - 1]
variant_of(c) = rest(c)[strstrt(rest(c), ':') + 1:]
label(c) = (mode_of(c) eq '802.15.4' ? model_of(c).' 802.15.4' : model_of(c).' '.mode_of(c).' Mb/s').' '.variant_of(c)
key(c) = strcol(1).':'.strcol(2).':'.strcol(3)
set output outdir.'/link-distance.svg'
set xlabel '3-D distance (m)'
plot for [c in cases] datafile using ((key(c) eq c) ? $5 : 1/0):9 with linespoints title label(c)
set output outdir.'/link-rss.svg'
set xlabel 'mean RSS (dBm)'
plot for [c in cases] datafile using ((key(c) eq c) ? $6 : 1/0):9 with linespoints title label(c)
