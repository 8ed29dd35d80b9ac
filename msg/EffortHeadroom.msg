# How close one joint is to the running strategy's safe effort limit, from the latest reading.
string joint
float64 effort_nm            # NaN when the reading lacks the joint
float64 limit_nm
float64 headroom_nm          # limit − |effort| (negative: over the limit)
float64 ratio                # |effort| / limit
