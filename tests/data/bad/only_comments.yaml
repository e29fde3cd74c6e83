# Only comments here.
#
# schema_version: 1
