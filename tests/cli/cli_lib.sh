# Shared by the command-line tests (sourced): set-up of the scratch folder and running a command
# with its exit code, output and a check for sanitizer reports.

# cli_setup RAD SCRATCH_DIR: sets $rad to RAD's absolute path, empties SCRATCH_DIR and enters it;
# any other number of arguments prints the script's usage and exits 2.
cli_setup() {
  if [ $# -ne 2 ]; then
    echo "usage: $0 RAD SCRATCH_DIR" >&2
    exit 2
  fi
  rad=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
  rm -rf "$2"
  mkdir -p "$2"
  cd "$2"
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# exit_code CMD...: prints CMD's exit code; its output lands in out.txt and err.txt. A sanitizer
# report or an uncaught exception fails the test.
exit_code() {
  local code=0
  "$@" >out.txt 2>err.txt </dev/null || code=$?
  if grep -qE 'Sanitizer|runtime error:|terminate called' err.txt; then
    cat err.txt >&2
    fail "$* reported a sanitizer error or an uncaught exception"
  fi
  echo "$code"
}
