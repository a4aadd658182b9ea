# Sourced by the scripts: runs named stages, times them, and prints a summary table at the end.
_stage_names=()
_stage_secs=()
stage() {
  local name=$1; shift
  local t0=$SECONDS
  echo "==> $name"
  if "$@"; then
    _stage_names+=("$name"); _stage_secs+=($((SECONDS - t0)))
    echo "==> $name: done in $((SECONDS - t0)) s"
  else
    local rc=$?
    _stage_names+=("$name (FAILED rc=$rc)"); _stage_secs+=($((SECONDS - t0)))
    stage_summary
    exit $rc
  fi
}
stage_summary() {
  echo "==> stage times"
  local i total=0
  for i in "${!_stage_names[@]}"; do
    printf '    %-40s %6d s\n' "${_stage_names[$i]}" "${_stage_secs[$i]}"
    total=$((total + _stage_secs[$i]))
  done
  printf '    %-40s %6d s\n' "total" "$total"
}
