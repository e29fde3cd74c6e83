#!/usr/bin/env bash
# What the hardware backend refuses, and where: a bad channel map or pressure calibration at
# validate (exit 2, file:line:col), a serial line too slow for the loop, a watchdog shorter than
# two periods, a key file with loose permissions (validate and run) or missing (run), and at the
# start of a run, with a clear message: no comedi device, no board answering.
source "$(dirname "$0")/lib/preamble.bash" "$@"
scenario=scenarios/hardware_air_walking.yaml
expect() {  # expect CODE WORDS COMMAND...: exit CODE and WORDS in the output
  local code=$1 words=$2; shift 2
  set +e; "$@" > "$tmp/out" 2>&1; local rc=$?; set -e
  [ "$rc" = "$code" ] || fail "exit $rc, expected $code: $* : $(cat "$tmp/out")"
  grep -qF -- "$words" "$tmp/out" || fail "no '$words' in: $(cat "$tmp/out")"
}
"$exe" hw keygen "$tmp/board.key" > /dev/null
key=(--set "hardware.transport.key_file=$tmp/board.key")

sed 's/^17,output,LF.gamma,flexor.outlet$/17,output,LM.elbow,flexor.outlet/' hardware/robot5/channel_map.csv > "$tmp/map.csv"
expect 2 "map.csv:26:11" "$exe" validate "$scenario" "${key[@]}" --set "hardware.channel_map=$tmp/map.csv"
expect 2 "'LM.elbow' is not a joint" "$exe" validate "$scenario" "${key[@]}" --set "hardware.channel_map=$tmp/map.csv"
grep -v "^5,output" hardware/robot5/channel_map.csv > "$tmp/short.csv"
expect 2 "LF.cf.flexor.outlet has no output channel" "$exe" validate "$scenario" "${key[@]}" --set "hardware.channel_map=$tmp/short.csv"
sed 's/^RF.cf.extensor,0.3712,-6.9159$/RF.cf.extensor,zero,-6.9159/' hardware/robot5/pressure_calibration.csv > "$tmp/p.csv"
expect 2 "p.csv:" "$exe" validate "$scenario" "${key[@]}" --set "hardware.pressure_calibration=$tmp/p.csv"
expect 2 "cannot carry a command and a sensor frame" "$exe" validate "$scenario" "${key[@]}" --set hardware.transport.kind=serial \
  --set hardware.transport.serial.baud=115200
expect 2 "shorter than two control periods" "$exe" validate "$scenario" "${key[@]}" --set gait.control_rate=500Hz --set hardware.safety.watchdog=3ms
cp "$tmp/board.key" "$tmp/loose.key"; chmod 644 "$tmp/loose.key"
expect 2 "readable" "$exe" validate "$scenario" --set "hardware.transport.key_file=$tmp/loose.key"
expect 2 "readable" "$exe" run "$scenario" --set "hardware.transport.key_file=$tmp/loose.key" --out "$tmp/loose"
[ ! -e "$tmp/loose" ] || fail "a refused start made a run folder"
# A missing key stops the start (the run folder says failed), naming the file.
expect 1 "$tmp/none.key" "$exe" run "$scenario" --set "hardware.transport.key_file=$tmp/none.key" --out "$tmp/nokey"
expect 0 "ok" "$exe" validate "$scenario" --set "hardware.transport.key_file=$tmp/none.key"  # the key may live on the robot's computer only

expect 1 "/dev/comedi-none" "$exe" run "$scenario" --set hardware.transport.kind=comedi --set hardware.transport.comedi.device=/dev/comedi-none \
  --out "$tmp/comedi"
grep -qi "cannot open" "$tmp/out" || fail "the comedi message does not say it cannot open the device: $(cat "$tmp/out")"
python3 -c "import json,sys; m=json.load(open(sys.argv[1])); assert m['status']=='failed', m['status']" "$tmp/comedi/manifest.json"
expect 1 "no answer from the board" "$exe" run "$scenario" "${key[@]}" --set hardware.transport.udp.port=47390 \
  --set hardware.transport.udp.local_port=47391 --set hardware.transport.connect_timeout=200ms --out "$tmp/noboard"
