# Each bad material parameter must raise ValueError naming it and its allowed range, at construction
# and on assignment (density, a base-class attribute, by validate()), before any step.
import json
import sys

from yade.wrapper import CohesiveTensileMat

cases = json.loads(sys.argv[1])
out = []
for name, value in cases:
    messages = []
    try:
        CohesiveTensileMat(**{name: value})
        messages.append(None)
    except ValueError as err:
        messages.append(str(err))
    m = CohesiveTensileMat()
    try:
        setattr(m, name, value)
        m.validate()  # density belongs to the base class: checked by validate(), which disk() calls
        messages.append(None)
    except ValueError as err:
        messages.append(str(err))
    out.append([name, value, messages])
print('RESULT ' + json.dumps(out))
