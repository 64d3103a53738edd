# Copies a google/rpc/*.proto to swingplate/_rpc/ with its package renamed, so
# the Python stubs decoding the error details live inside the swingplate
# package: generating google/rpc/ as-is would create a top-level `google.rpc`
# that could clash with (or shadow) the real `google` namespace package and
# googleapis-common-protos. The wire format does not depend on the package;
# Any type URLs are matched by the original names (google.rpc.BadRequest).
# Usage: cmake -DINPUT=... -DOUTPUT=... -P private_rpc_proto.cmake
file(READ ${INPUT} text)
string(REPLACE "package google.rpc;" "package swingplate._rpc;" text "${text}")
file(WRITE ${OUTPUT} "${text}")
