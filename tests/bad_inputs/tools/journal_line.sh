#!/bin/sh
# journal_line.sh PAYLOAD: prints the journal line PAYLOAD,CHECK (CHECK: the first 8 hex digits of
# the SHA-256 of PAYLOAD, as experiments/suite/src/journal.cc writes it), for cases that forge lines.
printf '%s,%s\n' "$1" "$(printf '%s' "$1" | sha256sum | cut -c1-8)"
