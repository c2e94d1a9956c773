# awk -f keep_lines.awk raw.1 > page.1
# help2man turns an indented block of --help into one .IP paragraph, which man then fills into one
# run of text ("calm: w = 0 uniform: u = u0, v = v0"). The field list has one item a line, so
# inside .IP blocks every line break is kept (.br); prose paragraphs (.PP) are filled as before.
/^\./ { block = ($0 == ".IP"); text = 0; print; next }
{ if (block && text) print ".br"; text = 1; print }
