#!/usr/bin/env bash
# Run the test suite with the ROS networking rule: localhost-only discovery, our own domain, a temp log dir.
set -euo pipefail
cd "$(dirname "$0")/.."
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( (RANDOM % 90) + 5 ))}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$(mktemp -d -t xen-roslog-XXXXXX)}"
exec .venv/bin/python -m pytest -q "$@"
