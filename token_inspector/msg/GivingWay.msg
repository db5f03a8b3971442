# Whom a team robot's inspector gives way to (token_inspector.give_way), latched on
# inspector/giving_way whenever that changes. Its mates never give way to a robot that gives
# way to them; of two that give way to each other, the one that began later drives on.
Header header         # stamp: when it began giving way, or stopped
string robot          # the robot's namespace, e.g. tb3_1
string mate           # the team mate it gives way to; empty while it gives way to none
