# Sourced by the bench scripts that time whole commands (tune_mpi.sh, verify_campaign.sh):
# a scratch folder removed on exit, and timed CMD... printing "wall user+sys" in seconds
# (GNU time; the command's stdout is dropped, its stderr shown only when it fails).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

timed() {
  /usr/bin/time -f "%e %U %S" -o "$work/time.txt" "$@" >/dev/null 2>"$work/err.txt" || { cat "$work/err.txt" >&2; return 1; }
  awk '{printf "%s %.3f\n", $1, $2 + $3}' "$work/time.txt"
}
