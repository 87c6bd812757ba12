# Help text (glint CMD --help, glint help TOPIC) to man(7) roff, every word
# kept: the usage line and prose filled, indented blocks kept as they are
# (.nf), and after "options:" each option a tagged paragraph (.TP) with its
# description joined. Used by man/generate.sh.
function esc(s) {
    gsub(/\\/, "\\e", s)
    gsub(/-/, "\\-", s)
    # roff's control characters; help2man's section and pattern marks
    if (s ~ /^[.'[\/]/)
        s = "\\&" s
    return s
}
function end_block() {
    if (verbatim) { print ".fi"; verbatim = 0 }
}
function end_option() {
    if (tag != "") { print ".TP"; print "\\fB" esc(tag) "\\fR"; print esc(body); tag = "" }
}
BEGIN { verbatim = 0; options = 0; tag = ""; para = 0 }
/^options:$/ { end_block(); print ".PP"; print "options:"; options = 1; next }
options && match($0, /^ +-/) && RLENGTH <= 7 {
    end_option()
    line = $0
    sub(/^ +/, "", line)
    split_at = match(line, /  +/)
    if (split_at) {
        tag = substr(line, 1, split_at - 1)
        body = substr(line, split_at + RLENGTH)
    } else {
        tag = line
        body = ""
    }
    next
}
options && /^ +[^ ]/ {
    line = $0
    sub(/^ +/, "", line)
    body = body == "" ? line : body " " line
    next
}
/^$/ { end_option(); end_block(); para = 1; next }
/^ / {
    if (para) { print ".PP"; para = 0 }
    if (!verbatim) { print ".nf"; verbatim = 1 }
    print esc($0)
    next
}
{
    end_option()
    end_block()
    if (para) { print ".PP"; para = 0 }
    print esc($0)
}
END { end_option(); end_block() }
