# Sourced by the training scripts. train_resumable EPOCHS OUT COMMAND...: runs the `orangesim
# train` COMMAND into OUT, going on from OUT's checkpoint (--resume) after a stop, and doing
# nothing once the training is over (stopped by its schedule, or EPOCHS epochs done).
train_resumable() {
  local epochs="$1" out="$2"
  shift 2
  local state="$out/checkpoint/state.json"
  if [ ! -f "$state" ]; then
    "$@" --out "$out"
  elif grep -q '"stopped": true' "$state" ||
    [ "$(sed -n 's/^  "epoch": \([0-9]*\).*/\1/p' "$state")" -ge $((epochs - 1)) ]; then
    echo "$out: trained already"
  else
    "$@" --out "$out" --resume
  fi
}
