"""Common English words one typo away from a word of the parser's domain ("sport" and "spot",
"insect" and "inspect", "alteration" and "alternation"): words people mean as written, so the
spelling rules (`spelling`) never read them as the domain word. Made from a full English word list
(Debian's wamerican) with `python benchmarks/scripts/near_domain_words.py WORDLIST`: every word of
4+ letters that the rules would otherwise respell.

The words are a selection from SCOWL (Spell Checker Oriented Word Lists), whose notice is kept as
its licence asks: "Copyright 2000-2011 by Kevin Atkinson. Permission to use, copy, modify,
distribute and sell these word lists, the associated scripts, the output created from the scripts,
and its documentation for any purpose is hereby granted without fee, provided that the above
copyright notice appears in all copies and that both that copyright notice and this permission
notice appear in supporting documentation. Kevin Atkinson makes no representations about the
suitability of this array for any purpose. It is provided "as is" without express or implied
warranty."
"""

from __future__ import annotations

_WORDS = """
    abound abounding abounds acoustics afterword afterwords aides aline alloyed aloe alteration altercation
    alternated alternates alternations amps analyst analyzers anythings appraisers apprise apprised apprises
    apprising apter arts asides assets aster astride atone avid await awaits awhile baits banes baser bases
    basks basses batch batched batches batching beaded bedsides bested besting bests betide betides bides
    bight bites blast blogged blogging blogs bodes bogged bogging bond bonding bonds bones books booth border
    bordering borders botch bothers bouncing breaded breading breads broth burns calfs canes canned canning
    cannon cans carts cases casks cataloger cataloguers catches catching cater censor censors chancel chancels
    cheat checker cheek cheeked cheeking cheeks chemicals chick chicks chile chock chocked chocking chocks
    chops chuck chucked chucking chucks cites clogged clogging clogs clone codes colon coloreds colors compete
    competed complected cones conformation conformations constrain cooks coordinated corks dafter darts dates
    daylights death deeded deeds defect defected defecting defection defections deject dejected dejecting
    dejection dejects dense dept depths descried descries detention detentions deter deters detest detested
    detesting detests devaluation devaluations distanced dither dogged dogging donut dorks dour dread dreaded
    dreading dreads eases eater eery emery epics essay essayed essaying essays ether evacuate evacuated
    evacuates evacuating evacuation evacuations examiners excepts excerpt exclusives explode exploded explodes
    exploding explorers fallowed farts fests fever fight filed files fills finis finises finishers firmed
    firming firms firs firsts fist flair flier flirt flogged flogging flogs fogged fogging follower forks
    formal forwards founding gage gaged gagged gagging gaging gaits gales games gammas ganged ganging gapes
    gashes gasps gates gauze gazes geeing geeks glisten glistened gooks gouge gouged gouges gouging hales
    hallowed halls halos hare hared haring harts hatch hatched hatches hatching hater headings heart heath
    heats heck heeded heeds hides hings hither hogged hogging hollowed hones hooks hoops hounding ides
    imagines inclement insect insects inventor inventors jested jesting jests jingle jogged jogging joints
    kites kooks lace lades lading lads lagged lagging lakes lames lands lapped lapping lase lased lasers
    lasses lasts latch latched latches latching late latex lather lats lazes leach leaded leafing leafs
    leaking leaning leans leas leasing least leeks legged legging lending lends lengthy lenses lever liar
    listed listener listens liter lither loading locks locution locutions lodes lodged lodging loges logger
    logos longed longing longs looms loons loops loots loser lugged lugging mamma manes mapper marts masks
    masses matched menses mere meres meted meteor meteors metro metros microphones mingle miter miters mites
    modems modest mods moles mopes mopped mopping moralities morality mores motes mother mothers mounding
    mules muter napping naps nears needled needy nerds nested nesting nests nether newer nites nodes noes
    noised noises nooks noose nose noshing notching nothings noting nowise oases observers ocher odder odes
    odors older optimal orderings otter otters ounce overage overages overlay ovoid paces pacts paint paints
    palace palaces panes pants parallels pares parks pars parses passed passel passels passer pastes patch
    patched patches patching pats peace peaces peach peaks pearlier pecks peeing peels peeps peers pees perks
    pests peter peters phonograph phonographs photons picks pint pints pisses placers plaice plates plead
    pleading pleads poise pones ports posses potion potions pots pounding preview previewed previewing
    previews print prints priors priory profited profiting prone prose prove proved proves proving purvey
    purveyed purveying purveys pusses quantifiers quantities quantity radiations rafter rapped rapping rapture
    raptures reader readied readying reals reamed reaming reams reaped reaping reaps reared rearing rears
    recorder reds reeks regulars rending rends requited rereads reside resides resister resisters rested
    retread revaluation revaluations revery reviewer reword reworded rewording rewords rides riles risible
    rites roads robe robed robes robing rooks root roots rounding rubdown rubdowns rubes ruble rubles rues
    rulers runes ruses sades sames samplers sans sapling saplings sapping saps sasses sates scabs scads scags
    scams scanner scanted scanting scants scare scared scaring scars scats seared searing seconds seeded
    seeding seeings seeming seep seeped seers sell semen senior seniors separates sequencers sever sewing
    sexes sexing shade shaded shading shake shaking shale shamed shaming shape shaped shaping shark sharked
    sharking sharp sharped sharping shave shaved shaving sheared shearing sheen sheep shell shingle shire
    shits shoos shore shored shoring shorts shout shouts shred shuts sidle sidles sigh sighs sights singe
    singled singles skiff skimp skips slapped slaps sleep sleeping sleeps slide slides slight slogged slogging
    slogs smart smarting smarts smells smelly smelt smite smites snags snapper snare snared snaring snide
    sniffled sniffs snipped snips snuff snuffed soaps soared soaring sounding spanned spare spared sparing
    spats spell spite spites spits sport sports spout spouts star stared stares staring stark starling
    starring startling starving stat stating stats steep steeped steeping stems stews sties stiff stiffed
    strife strike strikes stripe stripes strive strives strode stud studded studding studios studly studs
    sturdy suite sundown sundowns surrey surreys swans swapped swaps swatch swatches sweeper sweepings sweet
    sweets swell swirl tacks talks tanks tapped tapping tart taser tasted tasting teach teats teeing tense
    tensed tenses tensing tensor tensors tented tenting tents terns tester testis texted texting texts
    thermals thermos thongs tides tills tingle tings tonal tones totals tread treading treads trill tuns turds
    turfs tusks twill untie urns valuation valuations vanes vases vastly verily verities verity versification
    versified versifies versify versifying vested vesting vests vies viewer viewings vireo vireos visibly
    visions vocation vocations void wafts waifs wails waists wallowed wanes watchers watts weeded weeds weeing
    weeks weep weeping weeps whale wheat whens whiled whiles whine white whits width wight wile witched
    witches witching wither wits woks words worms wounding writs yapped yapping zapped zapping zests zither
    shills sills spills stalls stiles stilts swills
"""
NEAR_DOMAIN_WORDS: frozenset[str] = frozenset(_WORDS.split())
