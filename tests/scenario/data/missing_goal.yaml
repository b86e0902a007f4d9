name: missing_goal
description: no goal at all
