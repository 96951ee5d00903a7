agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsRed
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
agentInRoom agent0 roomIsGreen
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsBlue
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen
goNorth
goNorth
goNorth
goNorth
goNorth
goNorth
goSouth
goSouth
goSouth
goSouth
goSouth
goSouth
goEast
goEast
goEast
goEast
goEast
goEast
goWest
goWest
goWest
goWest
goWest
goWest
