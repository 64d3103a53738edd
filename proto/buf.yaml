# buf (npm @bufbuild/buf, tools/buf; installed by scripts/setup.sh): `buf lint`
# and `buf breaking` of the API, run by the tests (tests/proto, ctest proto.buf).
#
#   tools/buf/node_modules/.bin/buf lint proto
#   tools/buf/node_modules/.bin/buf breaking proto --against proto/releases/swingplate-v1-0.1.0.binpb
#
# The baseline is the image of the last release's proto (proto/releases/); at a
# release, add that release's image (buf build proto --exclude-source-info -o
# proto/releases/swingplate-v1-X.Y.Z.binpb) and point the test at it.
version: v2
modules:
  - path: .
    # A verbatim copy of googleapis' google/rpc (status, error_details): its
    # package must stay google.rpc, the type URLs of grpc-status-details-bin
    # name it (PACKAGE_VERSION_SUFFIX would ask for google.rpc.v1).
    excludes:
      - google
lint:
  use:
    - STANDARD
  # Exceptions: each fix would break the v1 JSON format or every client's
  # generated code, which v1 promises to keep; a v2 would take the fixes.
  ignore_only:
    # Enum value names are the JSON format ("kind": "STOP_SEMICYCLES",
    # "kind": "FRICTION_LOCKING" in Event): prefixing them with STOP_KIND_ /
    # KIND_ changes every JSON document and every client's constants.
    ENUM_VALUE_PREFIX:
      - swingplate/v1/scenario.proto
      - swingplate/v1/service.proto
    # RunSweep takes SweepRequest/returns SweepResponse, GetModelInfo returns
    # ModelInfo, the job calls return Job/JobUpdate: renaming the messages is
    # wire- and JSON-compatible but breaks the generated code of every client
    # (C++, Python, the dashboard) and the names reflection shows; giving each
    # RPC its own response message would change the wire format.
    RPC_REQUEST_STANDARD_NAME:
      - swingplate/v1/service.proto
    RPC_RESPONSE_STANDARD_NAME:
      - swingplate/v1/service.proto
    RPC_REQUEST_RESPONSE_UNIQUE:
      - swingplate/v1/service.proto
breaking:
  # What v1 promises: the binary wire format and the proto JSON format (field
  # numbers, names, types, enum values). FILE would also refuse moving a type
  # between files, which neither format sees.
  use:
    - WIRE_JSON
