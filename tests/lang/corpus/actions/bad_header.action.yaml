# not an action: the kind key is missing
name: bad_header
arm: right
