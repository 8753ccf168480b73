# Sourced by start.sh and stop.sh: the pid of a daemon this cluster
# started, read from $dir/run/<name>.pid and checked (never found by name).
daemon_pid() {
  local name=$1 file="$dir/run/$1.pid" pid
  [ -s "$file" ] || return 1
  pid=$(cat "$file" 2>/dev/null) || return 1
  [ -n "$pid" ] && [ -d "/proc/$pid" ] || return 1
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$name" ] || return 1
  # A daemon that has exited stays a zombie for a moment: not alive.
  case "$(sed -e 's/^.*) //' "/proc/$pid/stat" 2>/dev/null | cut -c1)" in Z|X|"") return 1 ;; esac
  echo "$pid"
}
