"""The words of an advance: numbers and lengths, the nouns of a segment, advance verbs, the
lane, alternation and the filler an advance sentence may hold."""

from __future__ import annotations

import re

NUM_WORDS = {"half a dozen": 6, "a dozen": 12, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
              "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
             "nineteen": 19, "twenty": 20, "twenty-four": 24, "thirty": 30}
NUM = r"(\d+(?:\.\d+)?|" + "|".join(sorted(NUM_WORDS, key=len, reverse=True)) + r")"
#: a count of legs ("four bounds"); "one" is left out: "one moves 2 m" is a robot
COUNT = r"(\d+|" + "|".join(sorted((k for k in NUM_WORDS if k != "one"), key=len, reverse=True)) + r")"
UNIT = r"(?:m|meters?|metres?|mtrs?)"
LEN = NUM + r"\s+" + UNIT
SEG = (r"(?:segments?|steps?|legs?|bounds?|increments?|hops?|stages?|jumps?|chunks?|stretches?|sections?|moves?|advances?|strides?|"
        r"dash(?:es)?|rushes|sprints?|pieces?|portions?|intervals?|spans?|lengths?|bursts?|runs?|leaps?|leapfrogs|shifts?|relocations?|displacements?)")
#: what a segment may be called besides its noun: "2 m leapfrog segments", "three equal bounds", "3 m alternating hops"
SEG_MOD = (r"(?:(?:equal|even|equal-length|equally sized|same-length|alternating|alternate|successive|consecutive|separate|individual|"
           r"leap-?frog|overwatch|bounding|forward)\s+)*")
#: a count said of each robot ("four bounds each", "per robot") or of the whole advance ("in total", "between them")
PER_ROBOT = (r"(?:each|apiece|a piece|per (?:robot|spot|unit|agent|side|lane)|for each(?:\s+(?:robot|spot|one|of them))?|(?:by|from|of) each(?:\s+(?:robot|spot|one|of them))?|"
             r"each (?:robot|spot)|a robot|a spot)")
IN_ALL = r"(?:in total|total|overall|altogether|in all|combined|all told|between them|between the two(?: of them)?|between both(?: robots| spots)?|for the team|for the pair)"
VERB = (r"advanc\w*|leap-?frog\w*|bound(?:s|ed|ing)?|travers\w*|progress\w*|(?:push|hop|step|creep|inch)(?:es|s|ed|ped|ping|ing)?\s+(?:forward|ahead|on|onwards?)|"
         r"mov(?:e|es|ed|ing)\s+(?:forward|ahead|onwards?|down|along|up)|go(?:es)?\s+(?:forward|ahead|down|along)|head(?:s)?\s+(?:down|forward)|"
         r"cover(?:s|ed|ing)?|get(?:s)?\s+(?:\S+\s+){0,3}?to|mov(?:e|es|ed|ing)|walk\w*|drive\w*|"
         r"(?:pop|mosey|trundle|stroll|amble)(?:s|ed|ped|ing|ping)?\s+(?:down|along|over|up|on)|"
         r"(?:press|push|edge|inch|creep|crawl|roll|march|proceed|continue|travel|leap|jump|hop|step|go|head|take|bring|send|lead|guide|mobili[sz])\w*"
         r"(?:\s+(?:on|forward|ahead|onwards?|along|down|up))?|(?:make|makes|making|work|works|working)\s+(?:your|their|its|our) way")
LANE = (r"(?:one|a) lane each|(?:each\s+)?in (?:separate|parallel|different) lanes|"
        r"(?:down|along|up|through|across|over|to|toward|towards|for|on|until|till|reach(?:ing|es)?)?\s*(?:the\s+)?(?:lane|corridor|route|path|track|course)\s*'s\s+(?:far\s+|full\s+|whole\s+|entire\s+)?(?:end|length)|"
        r"(?:down|along|over|for|across)?\s*(?:the\s+|their\s+|its\s+)?(?:(?:full|whole|entire)\s+)?(?:lane|corridor|route|path|track|course)\s+length|"
        r"(?:until|till|to)\s+(?:you\s+|they\s+|both\s+|we\s+)?(?:finish|finishing|complete|completing)\s+(?:the\s+|their\s+|its\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course)|"
        r"(?:until|till)\s+(?:the\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course)\s+(?:(?:is|are)\s+(?:finished|done|covered|complete|completed|over)|ends?|runs out|finish(?:es)?)|"
        r"(?:up\s+)?to\s+the\s+finish(?:\s+line)?|"
        # "to the lane end", "until the corridor end"
        r"(?:(?:up\s+)?to|until|till|reach(?:es|ing)?|at)?\s*(?:the\s+|their\s+)?(?:far\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course)\s+ends?|"
         r"(?:down|along|up|through|across|over|to|toward|towards|for|on)?\s*(?:the\s+|their\s+|its\s+|our\s+|both\s+)?(?:far\s+)?(?:(?:full|whole|entire)\s+)?(?:length of (?:the\s+)?|end of (?:the\s+)?)?"
         r"(?:(?:parallel|separate|respective|own|individual|adjacent|side-by-side)\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course|range)|(?:to|until)\s+(?:the\s+)?(?:far\s+)?end(?:\s+of the\s+(?:lane|corridor|route|path|track))?|"
         r"(?:the (?:full\s+|whole\s+|entire\s+)?|(?:full|whole|entire)\s+)length(?:\s+of the\s+(?:lane|corridor|route|path|track))?|"
         r"until (?:both|they) reach the end(?:\s+of the\s+(?:lane|corridor))?|(?:at|to|until|reach|reaches)?\s*(?:the|its|their) (?:far\s+)?end(?:\s+of\s+(?:the|it))?|"
         r"(?:all\s+|the\s+)?(?:whole|entire|full) way(?:\s+(?:down|along|to the end of)\s+the\s+(?:lane|corridor|route|path|track))?")
#: a robot's move: "spot_a advances 3 m", "B hops", "the other leaps"
MOVES = (r"advances?|moves?|goes|go|bounds?|hops?|steps?|leaps?|jumps?|walks?|drives?|travels?|covers?|heads?|pushes|creeps?|dashes|rushes|sprints?|"
         # the robot doing what the other did: "B does likewise", "the robot A do the same"
         r"(?:does|do|did)\s+(?:likewise|the same(?:\s+thing)?|so too)|(?:pops|moseys|trundles|strolls|ambles)\s+(?:down|along|over|up|on)")
#: the whole way in one leg: "in one go", "in a single movement", "one go each"
#: (not "the left one go first": "one" a robot there, "go" its verb)
ONE_GO = (r"(?:(?:in|with)\s+)?(?:one|a single)\s+(?:go(?!\s+(?:first|second|next|last|ahead|forward)\b)|movement|push|stretch)(?:\s+(?:each|apiece|per robot|for each(?:\s+robot)?))?|"
          r"(?:in|with)\s+(?:one|a single)\s+(?:move|run|dash|sprint)(?=\s*(?:,|;|$))")
#: a second thing the robot that stands does, which it can do standing: "holds still and watches"
STILL_TOO = (r"(?:\s+and\s+(?:watches|watching|observes|observing|looks on|looking on|keeps watch|keeping watch|films|filming|guards|guarding|"
             r"waits|waiting|covers|covering|provides cover|gives cover|keeps an eye out))?")
ALTERNATE = (
    # "take turns advancing 3 m", "alternate advancing by 4 m": the length is each turn's
    r"(?!alternating\s+(?:advance|move|bound|hop|step|leap|jump)\s+\d)(?:(?:take|taking|takes|took)\s+(?:it\s+in\s+)?turns?(?:\s+to)?|alternat(?:e|es|ing))\s+(?:advancing|moving|bounding|hopping|going|stepping|leaping|jumping|advance|move|bound|hop|go|step|leap|jump)(?:\s+(?:forward|ahead|on))?(?:\s+by)?(?:\s+" + LEN + r")?|"
    # "the robots alternate legs", "alternate turns": what alternates, its noun
    r"alternat(?:e|es|ing)\s+(?:the\s+|their\s+)?(?:turns|" + SEG + r")(?!\s+of\b)|"
    # "in sequence", "one by one", "never both moving"
    r"(?:in\s+sequence|sequentially|one by one|in series|serially|one after another|in succession|successively)|"
    r"(?:but\s+)?never both(?:\s+(?:moving|at once|at the same time|together|in motion))?|"
    # "one 4 m segment at a time", "while Spot A covers" (the other robot by its name)
    r"one\s+(?:" + LEN + r"\s+)?" + SEG + r"\s+at a time|"
    r"(?:while|as|whilst)\s+(?:spot|robot)\s*[-_]?\s*[a-z0-9]\w*\s+(?:holds?|waits?|covers?|stays?|stands?|remains?|watches|keeps? watch|overwatches|"
    r"(?:provides?|gives?|keeps?|maintains?|holds?)\s+(?:overwatch|cover))"
    r"(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?" + STILL_TOO + r"|"
    r"(?:while\s+|by\s+|in\s+)?(?:strictly\s+|always\s+|mutually\s+)?(?:alternat\w*(?:\s+(?:pattern|fashion|manner|style|sequence|mode|rhythm))?(?:\s+with\s+the\s+other(?:\s+one|\s+robot)?)?(?:\s+(?:who|which (?:robot|spot|one))\s+(?:moves|goes|leads|advances|bounds)(?:\s+(?:first|next))?)?|(?:take|taking|takes|in) (?:it\s+)?(?:in\s+)?turns?|turn by turn|by turns?|turn and turn about|turn about|"
    r"(?:(?:in|play|playing|plays|do|doing|does)\s+)?leap-?frog\w*(?:\s+(?:over\s+|past\s+)?(?:each other|one another|the other(?:\s+one|\s+robot|\s+spot)?|fashion|style|maneuver|manoeuvre|pattern|formation|movement|drill|exercise|routine|"
    r"operation|procedure|thing|demo|demonstration|trial|test|game|sequence|bit|mode|method|technique|approach|scheme|plan))?|(?:only\s+)?one (?:robot |spot |of them |of the two )?(?:(?:moving|moves|advancing|going|bounding|in motion)\s+)?at a time|(?:only\s+)?one (?:robot|spot|of them) (?:each|every|per) (?:time|turn)|"
    r"(?:each|every|one) (?:robot|spot)\s+in turn\s+(?:advances?|moves?|goes|bounds?|steps?|hops?)(?:\s+" + LEN + r")?|"
    r"(?:(?:the\s+)?(?:robots|spots|they)\s+(?:advance|move|go|bound|step|hop)\s+" + LEN + r"\s+)?(?:each\s+)?(?:in turns?|by turns|alternately|in alternation)|"
    r"one (?:robot |spot |of them )?(?:moving|moves|move|advancing|advances|advance|going|goes|go|bounding|bounds|bound)\s*(?:,\s*(?:and\s+)?|\s+(?:and|while|as)\s+)(?:one|the other)(?:\s+one|\s+robot|\s+spot)?\s+"
    r"(?:holding|holds|hold|waiting|waits|wait|covering|covers|cover|watching|watches|watch|staying|stays|stay|standing|stands|stand|resting|rests|rest)(?:\s+(?:still|put|overwatch|guard|position|in place|stationary|watch))?" + STILL_TOO + r"|"
    r"(?:using\s+|with\s+|in\s+)?(?:a\s+)?bounding overwatch|"
    # "spot_a first, the other following": the other robot after the first, in turn
    r"(?:and\s+|with\s+)?the other(?:\s+one|\s+robot|\s+spot)?\s+(?:following|follows|goes second|going second|moving second|second|next|after it)(?=\s*(?:,|;|$))|(?:and\s+|then\s+)?(?:they\s+)?(?:swap\w*|switch\w*|trad(?:e|es|ed|ing)|exchang\w*|rotat\w*|chang(?:e|es|ed|ing)(?=\s+(?:the\s+)?(?:turns?|lead|leader|roles|places)\b))"
    r"(?:\s+(?:off|over|round|around|about))?(?:\s+(?:(?:the\s+)?(?:lead|leader|leaders|front|point|turns?)|roles|places|positions|over))?(?:\s+(?:between|among)\s+(?:the\s+)?(?:two\s+)?(?:robots|spots|them))?"
    r"(?:\s+(?:robots|spots))?(?:\s+(?:each|every|per|after each|after every|at each|at every)\s+(?:time|turn|" + SEG + r"))?|trading off|keep alternating(?: like that)?|"
    # "Spot A holds while B moves, and the other way round": the roles swapped, which is alternation
    r"(?:and\s+)?(?:the other way (?:round|around)|vice versa)|"
    r"(?:and\s+)?(?:they\s+)?(?:(?:will|should|must|can|are to)\s+)?(?:keep|keeps|kept|go on|goes on|carry on|carries on)\s+(?:them\s+|the robots\s+|the spots\s+|both\s+)?(?:on\s+)?(?:swapping|switching|alternating|trading|taking turns|leapfrogging|rotating|exchanging)(?:\s+(?:roles|places|positions|like that))?|"

    r"one (?:robot )?(?:always )?(?:holds?|holding|keeps?|keeping|covers?|covering|provides?|providing|watch(?:es|ing)?|stays?|staying|stands?|standing|waits?|waiting)"
    r"(?:\s+(?:overwatch|guard|watch|cover|still|position|in place|put|back|behind|stationary))?" + STILL_TOO + r"\s+(?:while|as|when)\s+the other(?:\s+one)?\s+(?:moves?|advances?|bounds?|goes)"
    r"(?:\s+" + LEN + r")?(?:\s+(?:forward|ahead|on))?|"
    r"(?:one|each) (?:robot )?(?:moving|moves?|advances?|advancing|bounds?|bounding|goes|going)(?:\s+" + LEN + r")?\s+(?:while|as)\s+the other(?:\s+one)?\s+"
    r"(?:holds?|holding|covers?|covering|waits?|waiting|stays?|staying|stands?|standing|remains?|keeps?)(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?" + STILL_TOO + r"|"
    r"(?:and\s+)?never (?:move\s+|moving\s+|go\s+|going\s+)?(?:together|at once|simultaneously)|"
    r"while (?:one|the one|one robot|one spot|a robot) (?:is\s+)?(?:moves?|advances?|bounds?|goes|moving|advancing|bounding|going)\s*,?\s*the other(?:\s+one|\s+robot)?\s+"
    r"(?:(?:must|should|has to|will|is to)\s+)?(?:(?:be|is|stays?|remains?)\s+)?"
    r"(?:holds?|holding|waits?|waiting|covers?|covering|stays?|stands?|remains?|watches|watching|stationary|still|static|stopped|halted|in place)"
    r"(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?" + STILL_TOO + r"|"
    # "only one robot moves at any one time"
    r"(?:only\s+)?one (?:robot |spot |of them |of the two )?(?:(?:moving|moves|advancing|advances|going|goes|bounding|bounds|hopping|hops|stepping|steps|in motion|may move|can move|"
    r"is moving|should move|is in motion)\s+)?(?:at any (?:one |given )?(?:time|moment|point|instant)|at once)|"
    r"(?:while|as|whilst)\s+the other(?:\s+one|\s+robot|\s+spot)?\s+(?:holds?|waits?|covers?|stays?|stands?|remains?|watches|keeps? watch)"
    r"(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?" + STILL_TOO + r"|"
    r"(?:with\s+)?(?:each|one) (?:robot )?(?:always\s+)?(?:covering|covers|overwatching|watching|guards|guarding|protects|protecting) (?:while\s+|for\s+)?the other(?:\s+(?:one|moves|advances))?|(?:one|each) after the other|"
    r"(?:each|every) robot waiting for the other to finish its (?:segment|leg|bound|move|step) before moving|"
    r"(?:and\s+)?(?:a|each|one|every) (?:robot|spot) (?:only\s+)?(?:moves?|advances?|goes|bounds?|starts?|moving|advancing|going|bounding|starting)(?:\s+only)?\s+(?:once|after|when)\s+the other(?:\s+one|\s+robot)?\s+"
    r"(?:has\s+)?(?:finished|completed|ended|is done with|done with|stopped)(?:\s+(?:its|their|his|her))?(?:\s+(?:last|previous|own|current))?(?:\s+(?:" + SEG + r"|turn))?|"
    r"each waits for the other(?:\s*'s)? (?:segment|leg|bound|move|step) to finish|(?:they\s+)?never move at the same time|"
    r"(?:so that\s+|with\s+)?one (?:of them\s+|robot\s+|spot\s+)?(?:is\s+|stays\s+|remains\s+)?always (?:stationary|still|holding|in place|static|halted|stopped|at rest)|"
    # "one robot and then the other robot"
    # "each bound made only while the other robot is stationary"
    r"(?:(?:with\s+)?(?:each|every)\s+" + SEG + r"\s+(?:made|done|taken|happening)\s+)?only\s+(?:while|when|as long as)\s+the other(?:\s+(?:one|robot|spot))?\s+(?:is\s+)?"
    r"(?:stationary|still|holding|stopped|halted|at rest|waiting|standing still)|"
    # "at no point should both be moving", "one robot must always be still"
    r"(?:at no (?:point|time|stage|moment)|not at any (?:point|time|moment))\s+(?:(?:should|may|can|will|must|are|do|shall)\s+)?(?:both|the two|they both)(?:\s+(?:robots|spots))?\s+"
    r"(?:be\s+)?(?:moving|in motion|move|advancing|advance|going|go)(?:\s+(?:together|at once|simultaneously|at the same time))?|"
    r"one (?:of them |robot |spot )?(?:(?:must|should|has to|will|needs to|is to)\s+)?(?:always\s+(?:be|stays?|remains?|is)|(?:be|stays?|remains?|is)\s+always)\s+"
    r"(?:stationary|still|in place|static|halted|stopped|at rest|holding)|"
    # "one robot and then the other robot", "one moves, then the other (does)"
    r"one(?:\s+(?:robot|spot))?(?:\s+(?:" + MOVES + r"|go|move))?\s*,?\s+(?:and\s+)?then\s+the other(?:\s+(?:one|robot|spot))?(?:\s+(?:does|" + MOVES + r"))?(?=\s*(?:,|;|$))|"
    r"(?:then|and|,)\s+the other(?:\s+one)?\s+(?:" + MOVES + r"|pass(?:es)?|overtakes?|leapfrogs?|(?:leaps|jumps|moves|goes) past)"
    r"(?:\s+(?:it|them|the first(?:\s+one)?))?(?:\s+by)?(?:\s+" + LEN + r")?|stops)"
    r"(?:\s+(?:between|among|for)\s+(?:(?:the\s+)?(?:two\s+|both\s+)?(?:robots|spots|agents)|them(?:\s+both)?|the two(?:\s+of them)?|both of them))?|"
    # "wait for the other to bound 3 m", "each waits until the other has finished its leg"
    r"(?:and\s+)?(?:then\s+)?(?:(?:each|every|a|one)\s+(?:robot\s+|spot\s+)?)?(?:(?:should|must|has to|have to|needs? to|will)\s+)?(?:then\s+)?wait(?:s|ing)?\s+(?:for|on|until)\s+"
    r"the other(?:\s+(?:one|robot|spot))?(?:\s*'s\s+(?:" + SEG + r"|turn))?"
    r"(?:\s+to\s+(?:(?:bound|move|advance|go|hop|step|leap|jump|catch up|pass|overtake)(?:\s+(?:forward|ahead|on|up|past))?(?:\s+" + LEN + r")?|"
    r"(?:finish|complete|end|stop|arrive|land|settle)(?:\s+(?:its|their)\s+(?:own\s+)?(?:" + SEG + r"|turn))?)|"
    r"\s+(?:has\s+|to\s+have\s+)?(?:finished|done|completed|moved|stopped|arrived|landed|bounded|advanced)(?:\s+(?:its|their)\s+(?:own\s+)?(?:" + SEG + r"|turn))?)?"
    r"(?:\s+(?:first|too|as well|in turn|in its turn|before (?:moving|going|advancing|starting|setting off|it moves|it goes|its own (?:" + SEG + r"|turn))))?|"
    # "answers each bound with a 3 m bound of its own", "matches every move of the other"
    r"(?:then\s+)?(?:answers?|answering|responds?|responding|replies|replying|matches|matching|mirrors?|mirroring|echoes|echoing|counters?|countering)\s+(?:to\s+)?"
    r"(?:each|every)\s+(?:one\s+)?(?:of\s+(?:the other(?:\s+one)?\s*'s|its|their)\s+)?(?:" + SEG + r"|turn)(?:\s+of\s+the other(?:\s+one)?)?"
    r"(?:\s+(?:with|by)\s+(?:a|an|one|its own)(?:\s+" + LEN + r")?(?:\s+" + SEG + r")?(?:\s+of\s+its\s+own)?)?|"
    # overwatch as the manner of the advance: "an overwatch advance", "under overwatch"
    r"(?:in\s+|with\s+|under\s+|using\s+)?(?:an?\s+)?overwatch(?:es|ing|ed)?(?:\s+(?:style|fashion|mode|pattern|formation|manner|drill|exercise|maneuver|manoeuvre|operation|routine))?"
)
FILLER = (r"(?:(?:what|how) about if (?:we|you)\s+(?:had|have|got|get|let|made)(?=\s+(?:them|the|both)\b)|what if (?:we|you)\s+(?:had|have|got|get|let|made)(?=\s+(?:them|the|both)\b)|"
          r"yeah|yep|"  # a suggestion: "what if we had them leapfrog ..."
          r"(?:(?:i|we|she|he|they)\s+)?(?:'d|would|just|really)?\s*(?:like|love|want|wants|wanted)\s+to\s+(?:see|watch|film|observe)(?=\s+(?:the|them|it|how|both|a|an|this|robots?|spots?)\b)|"
          r"(?:demo|demonstration|trial|test|run|drill|exercise|procedure|mission|advance)\s+(?:steps|settings|parameters|params|config|configuration|details|spec|instructions|plan)(?=\s*:)|for the record|just so you know|fyi|as discussed|as agreed|as planned|as usual|(?:would|will|could)\s+it\s+be\s+possible\s+to|is\s+it\s+possible\s+to|they'll|they will|you'll|we'll|(?:a\s+|quick\s+)?(?:reminder|recap|refresher)\s+(?:of|on|about)(?:\s+the)?(?=\s*$)|(?:they|them|the robots|the spots|the two)\s+both|(?:i think\s+)?it(?:\s+(?:would|might|could)|'d)\s+be\s+(?:best|better|good|great|nice|ideal)\s+(?:if|to)|the two of them|complete|undertake|where|whereby|in which|but|(?:in\s+)?(?:the|this)\s+(?:order|sequence)(?:\s+of\s+(?:moves|movement|bounds))?(?:\s+is)?(?=\s*(?::|$))|(?:order|sequence)\s*(?=:)|the two(?=(?:\s+(?:then|now|together|both|should|must|will|can|are to))*\s*$)|both of them|please|perform|do|carry out|conduct|execute|run|make|use|using|we need to|need to|needs to|have to|has to|should|must|will|can|shall|are to|let|make|have|get|then|and|so|with|by|"
           r"(?:both|the two|the|all|two|our|my|these|those)?\s*(?:robots?|spots?|agents?|units|team|them|they)(?:\s+together)?|forward|ahead|onwards?|"
           r"total|in total|overall|like that|each other|one another|each|the|a|an|of|in|at|to|it|its|is|are|be|like|(?:the\s+)?pair|duo|both of them|"
           r"along|on|onwards?|all|way|over|up|down|by|for|between|among|amongst|(?:a\s+)?(?:total\s+)?distance(?:\s+of)?|long|time|each time|every time|"
           r"down ?range|downrange|movements?|the two of them|(?:after that|after this|then)(?=\s+(?:you|they|the|both|spot|robot))|"
           r"in (?:its|their|his|her) own lanes?|(?:its|their) own lanes?|throughout|thereafter|from then on|the whole time|all along|or anything(?:\s+(?:like that|else))?|"
           r"(?:it's|that's|which is|it is|that is)\s+(?:fine|ok|okay|alright|all right)(?=\s*(?:,|;|$)))")


#: "by thirds", "in halves": the lane in that many legs per robot; "half the lane": that part of it
PARTS = {"halves": 2, "thirds": 3, "quarters": 4, "fourths": 4, "fifths": 5, "sixths": 6}
FRACTIONS = {"half": 0.5, "a half": 0.5, "a third": 1 / 3, "one third": 1 / 3, "a quarter": 0.25, "one quarter": 0.25,
              "two thirds": 2 / 3, "three quarters": 0.75}


#: the words of an advance a misspelling is corrected to (typos.correct_word), besides the team's
#: robot ids and profiles
TYPO_WORDS = frozenset(["spot", "spots", "robot", "robots", "leapfrog", "leapfrogging", "alternate", "alternating", "alternately", "alternation", "segment", "segments", "bound", "bounds", "bounding", "increment", "increments", "metre", "metres", "meter", "meters", "first", "second", "lane", "lanes", "corridor", "overwatch", "advance", "advances", "advancing", "forward", "start", "starts", "starting", "lead", "leads", "leading", "turns", "each", "other", "until", "total", "steps", "hops", "legs", "stride", "strides", "distance", "length",
                        "needed", "needs", "wait", "coordinate"])


def num(text: str) -> float:
    return float(text) if re.match(r"\d", text) else float(NUM_WORDS[text])


def _centimetres(m: re.Match[str]) -> str:
    return f"{float(m.group(1)) / 100:g} m"


def normal(text: str) -> str:
    # centimetres as metres: "300 cm per bound" is 3 m
    text = re.sub(r"\b(\d+(?:\.\d+)?)\s*-?\s*(?:cm|centimet(?:er|re)s?)\b", _centimetres, text, flags=re.I)
    text = re.sub(r"(\d)(m|meters?|metres?)\b", r"\1 \2", text, flags=re.I)
    text = re.sub(r"\b(\d+|" + "|".join(NUM_WORDS) + r")\s*-\s*(m|meters?|metres?)\b", r"\1 \2", text, flags=re.I)
    # "order B-A-B-A": the capitals a list of moves
    text = re.sub(r"\b[A-Z](?:\s*(?:-|–|>|→|/)\s*[A-Z]\b)+", lambda m: ", ".join(re.findall(r"[A-Z]", m.group(0))), text)
    # "the right-hand robot" is the right one
    text = re.sub(r"\b(left|right)-hand(?:ed)?\b", r"\1", text, flags=re.I)
    # a robot dog is a robot ("both dogs", "the left dog")
    text = re.sub(r"\b(?:robot\s+)?dogs\b", "robots", text, flags=re.I)
    text = re.sub(r"\b(?:robot\s+)?dog\b", "robot", text, flags=re.I)
    # the other robot without its article: "one moves 3 m, other moves 3 m"
    text = re.sub(r"(?:(?<=^)|(?<=[,;:]\s)|(?<=\band\s)|(?<=\bthen\s))other\b(?=\s+(?:one|robot|spot|moves?|goes|advances?|bounds?|hops?|steps?|holds?|waits?)\b)",
                  "the other", text, flags=re.I)
    # "alt advance", "alt. bounds": the abbreviation of alternating before what alternates
    text = re.sub(r"\balt\.?(?=\s+(?:advanc\w*|mov\w*|bound\w*|legs?|hops?|steps?|seg|segments?|leap\w*|increments?)\b)", "alternating", text, flags=re.I)
    # ... or a clause of its own: "3 m hops, alt, B first"
    text = re.sub(r"(?<=[,;:]\s)alt\.?(?=\s*(?:,|;|\.|$))|^alt\.?(?=\s*(?:,|;|$))", "alternating", text, flags=re.I)
    # "A+B", "A & B": both robots by their letters
    text = re.sub(r"\b([A-Z])\s*(?:\+|&)\s*([A-Z])\b", r"\1 and \2", text)
    # a setting written as code or a form: "lead = spot_a", "segment_m=1.5" (a key with its unit: "1.5 m")
    text = re.sub(r"\b([a-z]+)_(m|cm)\s*=\s*(\d+(?:\.\d+)?)\b", lambda m: f"{m.group(1)}: {m.group(3)} {m.group(2)}", text, flags=re.I)
    text = re.sub(r"(?<=[A-Za-z_]{2})\s*=\s*(?=[\"'\w])", ": ", text)  # (not a coordinate: "x = 12")
    # an ordinal in figures: "spot_b 1st"
    text = re.sub(r"\b1st\b", "first", text, flags=re.I)
    text = re.sub(r"\b2nd\b", "second", text, flags=re.I)
    # "Right, A and B, ...": the word that opens a talk, not the right robot (unless the left one is said too)
    if not re.search(r"\bleft\b", text, flags=re.I):
        text = re.sub(r"^\s*right(?:\s+(?:then|so|crew|team|folks|everyone|lads|guys))?\s*,(?!\s*(?:[\d,;]|then\b|(?:" + "|".join(NUM_WORDS) + r")\b))\s*", "", text, flags=re.I)
    # "a formation advance" is the advance by the drill's name
    text = re.sub(r"\bformation\s+(?=(?:advance|movement|drill)\b)", "", text, flags=re.I)
    # "one single segment" is a single one
    text = re.sub(r"\bone\s+single\b", "a single", text, flags=re.I)
    # the sides as sailors say them: "the starboard unit", "the port robot"
    text = re.sub(r"\bstarboard\b", "right", text, flags=re.I)
    text = re.sub(r"\bport\b(?=\s+(?:units?|robots?|spots?|sides?|ones?|lanes?)\b)", "left", text, flags=re.I)
    # the lane by other names: "down the hallway", "along the aisle"
    text = re.sub(r"\b(?:hallway|hall|aisle|walkway|passageway|passage|gangway)(s?)\b", r"corridor\1", text, flags=re.I)
    text = re.sub(r"\b(the|their|its)\s+rows?\b", r"\1 lane", text, flags=re.I)  # "up the row" ("in a row" is consecutive)
    # the manner and its words as people also write them: "leap frog", "one after other"
    text = re.sub(r"\bone-at-a-time\b", "one at a time", text, flags=re.I)
    text = re.sub(r"\b(two|three)-(thirds|quarters)\b", r"\1 \2", text, flags=re.I)
    text = re.sub(r"\bleap\s+frog", "leapfrog", text, flags=re.I)
    text = re.sub(r"\b(one|each) after other\b", r"\1 after the other", text, flags=re.I)
    # a contraction written without its apostrophe: "theyre", "dont", "neednt"
    text = re.sub(r"\b(they|you|we)(re|ve)\b", r"\1'\2", text, flags=re.I)
    text = re.sub(r"\b(do|does|did|is|are|should|must|need|would|could|have|has)nt\b", r"\1n't", text, flags=re.I)
    text = re.sub(r"\b(there|that)s\b", r"\1's", text, flags=re.I)
    # "After, the robot A do the same", "once it's there B ...": the next robot's move after the first's
    text = re.sub(r"^\s*after(?:wards|\s+that)?\s*,\s*", "then ", text, flags=re.I)
    text = re.sub(r"\b(?:and\s+)?once\s+(?:it's|it is|it has got|it gets|it's got)\s+there\b(?:\s*,)?", "then", text, flags=re.I)
    # "First the right robot moves, after the left robot": "after" as "afterwards" once the first mover was said
    # ("..., after the left robot has stopped" is a clause of its own, and left as said)
    text = re.sub(r"(\bfirst\b[^,;.]*\b(?:moves|goes|advances|bounds|steps|hops|starts)\b\s*),\s*after\s+(?=the\s|spot|robot|unit)"
                  r"(?![^,;.]*\b(?:has|have|had|is|are|was|finish\w*|stop\w*|moves|moved|goes|went|arriv\w*|complet\w*|done|ends?|ended)\b)", r"\1, then ", text, flags=re.I)
    # "straight up their lanes", "straight to the end": the lane is straight anyway
    text = re.sub(r"\bstraight\s+(?=(?:up|down|along|ahead|forward|to the (?:far\s+)?end)\b)", "", text, flags=re.I)
    # "two and a half metres" is 2.5 m, "a metre per move" 1 m
    text = re.sub(r"\b(\d+|" + "|".join(k for k in NUM_WORDS if " " not in k) + r")\s+and\s+a\s+half\b(?=\s+(?:m|meters?|metres?)\b)",
                  lambda m: f"{num(m.group(1).lower()) + 0.5:g}", text, flags=re.I)
    text = re.sub(r"\ba\s+(?=(?:metre|meter)\s+(?:per|each|at a time|a go|a time)\b)", "1 ", text, flags=re.I)
    # a bare number beside metres said elsewhere: "10 metres, 2.5 at a time", "over the full 12"
    if re.search(r"\d\s*(?:m|meters?|metres?)\b|\b(?:meters?|metres?)\b", text, flags=re.I):
        text = re.sub(r"(?<![\w.])(\d+(?:\.\d+)?)(?=\s+at a time\b)", r"\1 m", text, flags=re.I)
        text = re.sub(r"\b((?:over|for|down|along|across)\s+the\s+(?:full|whole|entire)\s+\d+(?:\.\d+)?)(?!\s*(?:m|meters?|metres?)\b)(?!\.?\d)", r"\1 m", text, flags=re.I)
        # "three metres, to six": how far, the number alone at the end of its clause
        text = re.sub(r"(?<=[,;:]\s)((?:up\s+)?(?:to|until|till)\s+(?:\d+(?:\.\d+)?|" + "|".join(k for k in NUM_WORDS if " " not in k) + r"))(?=\s*(?:[,;.!]|$))",
                      r"\1 m", text, flags=re.I)
    # "is left to the operators" leaves a choice to someone; it is not the left lane
    text = re.sub(r"\b(is|are|be|been)\s+left\s+(?:up\s+)?to(?=\s+(?:you|us|them|the\s+(?:operators?|crew|team|field team|controllers?|handlers?|people))\b)",
                  r"\1 up to", text, flags=re.I)
    # a hedge after a length: "3 m or so" is 3 m
    text = re.sub(r"(\b\d+(?:\.\d+)?\s*(?:m|meters?|metres?)\b)\s+or\s+(?:so|thereabouts)\b", r"\1", text, flags=re.I)
    # "wait other robot": the preposition and article left out
    text = re.sub(r"\b(wait(?:s|ing)?)\s+(?:the\s+)?other\b", r"\1 for the other", text, flags=re.I)
    # the other robot by what it is to this one: "wait for its partner", "its teammate's bound"
    return re.sub(r"\b(?:its|their|his|her|the)\s+(?:partner|teammate|team-mate|buddy|mate|companion|twin|counterpart|peer|sibling|wingman|colleague)\b",
                  "the other", text, flags=re.I)


#: a segment said by where the robots stop: "stopping every 3 m", "with 3 m between stops" (read
#: before "stops" is read as one robot stopping for the other)
STOPS = (r"(?:stopp(?:ing)?|stops?|paus(?:e|es|ing)|halt(?:s|ing)?|hold(?:s|ing)?)\s+(?:after\s+)?(?:every|each)\s+" + LEN + r"|"
         r"(?:with\s+)?" + LEN + r"\s+between\s+(?:stops|halts|pauses|holds|waypoints|positions)")


def segment_patterns() -> tuple[str, ...]:
    return (
        # a label first: "Hop length: 4 m each" (before "4 m each" leaves the label unread)
        r"(?:segment|seg|step|leg|bound|hop|increment|stride|jump|leap)s?(?:\s+(?:length|size))?\s*(?::|=|-)\s*" + LEN,
        LEN + r"\s+(?:each|every|per|a)\s+turn",
        r"(?:in\s+)?(?:" + SEG + r")\s+of\s+" + LEN,
        # "twelve metres in steps of three": the unit said once, for the distance
        r"(?:in\s+)?(?:" + SEG + r")\s+of\s+" + NUM + r"(?=\s*(?:,|;|$))",
        r"(?:in\s+|using\s+|with\s+|by\s+)?(?:" + LEN + r"\s+(?:long\s+)?|" + LEN + r"-long\s+)" + SEG_MOD + SEG,
        LEN + r"\s+(?:each|every|per|a|for each)\s+" + SEG,
        LEN + r"\s+(?:at a time|per\s+(?:" + SEG + r"|move|turn)|(?:each|apiece)(?:\s+time|\s+(?:per|a|each|every)\s+(?:" + SEG + r"|move|turn))?|a go)",
        r"every\s+" + LEN,
        # "in 4.5 m goes": a go as a noun, after "in" (not "B 3 m goes first")
        r"in\s+" + LEN + r"\s+goes\b",
        r"(?:keep(?:ing)?|set(?:ting)?|fix(?:ing)?|hold(?:ing)?)\s+(?:the\s+)?" + SEG + r"\s+(?:at|to)\s+" + LEN,

        r"(?:each|every)\s+(?:time|turn|go)\s+" + LEN,
        # "each movement being 5 metres" (a movement alone is no segment: "in one movement" is how many)
        r"(?:each|every)\s+movement\s+(?:(?:is|being|of|will be|should be)\s+)?" + LEN,
        # "step 3 meter", "legs 2 m": the noun and its length, a clause of their own (not the verb: "to step 4 m")
        r"(?<!\bto )(?<!\bshall )(?<!\bwill )(?<!\bmust )(?<!\bshould )(?<!\bcan )(?:(?:each|every|per|one|a)\s+)?(?:segment|step|leg|stride|increment|stage)s?\s+(?:of\s+)?" + LEN + r"(?=\s*(?:,|;|$))",
        LEN + r"\s+(?:every|each)\s+(?:time|go)",
        LEN + r"\s+(?:at a|in a|per|a)\s+(?:stretch|push|go|spurt|shot)",
        r"(?:bound|hop|leap|jump|step)(?:s|ed|ing)?\s+(?:forward\s+|ahead\s+|on\s+)?by\s+" + LEN,
        r"(?:each|every)\s+" + SEG + r"\s+(?:(?:is|being|of|will be|should be)\s+)?" + LEN + r"(?:\s+long)?",
        r"(?:the\s+)?" + SEG + r"\s+(?:are|is|will be|should be|must be)\s+" + LEN + r"(?:\s+(?:long|each|apiece))?",
        r"(?:the\s+)?(?:segment|step|leg|bound|hop)\s+(?:length|size)\s*(?:of|is|=|:)?\s*" + LEN,
        LEN + r"\s+(?:segment|step|leg|bound|hop)\s+(?:length|size)",
        r"(?:one|each|it|the other(?:\s+one)?)\s+(?:robot\s+|spot\s+)?(?:(?:should|must|will|can|has to|is to|then)\s+)?"
        r"(?:advances?|moves?|goes|go|bounds?|steps?|hops?|leaps?|jumps?|walks?|drives?)\s+(?:forward\s+|ahead\s+|on\s+)?" + LEN
        # "each Spot goes 6 m down its lane" is how far it goes
        + r"(?!\s+(?:down|along|up|into|in total|total|overall|to|toward|towards|in all)\b)",
        LEN + r"\s+(?:each|every|per|a|for each)\s+" + SEG,
        r"(?:alternating|switching|swapping|trading off|changing)(?:\s+(?:the\s+)?(?:robots?|spots?|the lead|leader|roles))?\s+every\s+" + LEN,
        # "the right one goes first 2 m, then the left one 2 m": the first robot's leg ("goes first" is left to say who starts)
        r"(?<=\bfirst )" + LEN + r"(?=\s*,?\s*(?:and\s+)?then\b)",
    )
