"""Senses (what an inspection perceives) and which of the team's capabilities provide them.

Words name a sense ("thermally", "an infrared image", "the heat camera", "a colour photo"); a
team's capabilities are linked to senses through the skill synonyms, the words of the
capability's own name ("ir_cam" is thermal) and the profiles of the robots that have it ("Spot with
an infrared camera"), never through fixed capability names. An inspection then requires the
capability, spelled as the team spells it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from fleet.language.skills import canonical
from fleet.model import Mission

#: sense -> words that name it before or after a noun ("thermal", "IR", "colour") or as an adverb
SENSE_MODIFIERS: dict[str, tuple[str, ...]] = {
    "thermal": ("thermal", "thermally", "infrared", "infra-red", "ir", "heat", "temperature", "temperatures",
                "thermographic", "thermographically", "thermography", "thermic", "thermo", "flir", "lwir", "hot",
                "heat-sensing", "heat-seeking", "radiometric", "radiometrically", "pyrometric", "bolometric", "thermographical",
                "warmth", "thermal-imaging", "heat-imaging", "mwir", "swir"),
    "visual": ("visual", "visually", "visuals", "rgb", "color", "colour", "optical", "optically", "vlm", "vision",
               "vision-language", "visible", "visible-light", "visible-spectrum", "normal", "regular", "ordinary", "camera-based", "daylight",
               "photographic", "photographically", "colored", "coloured", "full-colour", "full-color", "true-colour", "true-color",
               "optic", "vision-based", "sight", "eyesight", "eye", "pictorially",
               # what a scene looks like, and looking at it with eyes or a vision model
               "appearance", "eyes-on", "eyeball", "vqa", "vision-language-model", "camera-eye",
               # electro-optical: a camera of visible light, as a military or survey brief says it ("the EO camera")
               "eo", "electro-optical", "electro-optic", "electrooptical"),
    "acoustic": ("acoustic", "acoustically", "audio", "sound", "sounds", "noise", "microphone", "ultrasonic"),
    "gas": ("gas", "gases", "chemical", "chemically", "methane", "smell", "odour", "odor", "air-quality"),
    "depth": ("lidar", "depth", "3d", "laser"),
    "radiation": ("radiation", "radiological", "geiger", "gamma"),
}
#: nouns that name a reading of one sense on their own ("a photo" is visual)
SENSE_NOUNS: dict[str, tuple[str, ...]] = {
    "visual": ("photo", "photos", "photograph", "photographs", "picture", "pictures", "snapshot", "snapshots",
               "visuals", "video", "videos", "footage", "film", "photography", "pic", "pics", "appearance", "appearances", "stills",
               "description", "descriptions"),
    "thermal": ("thermogram", "thermograms", "thermograph", "thermographs", "thermography", "temperature", "temperatures",
                "heatmap", "heatmaps", "heat-map", "heat-maps", "warmth",
                # "the thermals", as "the visuals": the readings themselves
                "thermals"),
    "acoustic": ("recording", "recordings"),
}
#: verbs that name an inspection of one sense ("photograph POI 1")
SENSE_VERBS: dict[str, tuple[str, ...]] = {
    "visual": ("photograph", "photographs", "photographed", "photographing", "film", "films", "filmed", "filming", "snap", "snapped",
               "video", "videos", "videoed", "videotape", "videotaped", "eyeball", "eyeballs", "eyeballed", "eyeballing",
               # what the vision-language model does: "have it describe both POIs"
               "describe", "describes", "described", "describing"),
    "acoustic": ("listen", "listened"),
    "gas": ("sniff", "sniffed", "smell"),
}
#: words that say which part of a reading is wanted and no more ("the surface temperature", "the
#: outer appearance"): read with the sense word they stand before
SENSE_QUALIFIERS = ("surface", "skin", "external", "exterior", "outer", "outside", "overall", "general")
#: instruments that name a sense on their own, when no sense word qualifies them ("with the camera",
#: "a camera inspection", "the camera robot" are visual; "the thermal camera" is thermal). Not the
#: plural: "the cams" may be every robot's camera, thermal ones too.
SENSE_INSTRUMENTS: dict[str, tuple[str, ...]] = {
    "visual": ("camera", "cam",
               # an eye sees light: "inspect it by eye" (not "eyes": "both robots' eyes" may be every sensor)
               "eye"),
}
#: words of capability names and profiles that mean no sense (moving, holding, reporting)
_NOT_SENSING = frozenset({"navigate", "wait", "pick", "place", "open", "close", "clean", "fill", "power_on", "power_off"})


@dataclass
class Senses:
    """The senses a team can inspect with: sense -> the capability (in the team's spelling)."""

    capability: dict[str, str] = field(default_factory=dict)
    #: robot id -> its senses
    of_robot: dict[str, tuple[str, ...]] = field(default_factory=dict)

    @classmethod
    def of(cls, team: Mission) -> Senses:
        s = cls()
        for r in team.robots:
            words = _words(r.profile)
            mine: list[str] = []
            for c in sorted(r.capabilities):
                if canonical(c) in _NOT_SENSING:
                    continue
                found = senses_of_capability(c)
                if not found and len([x for x in r.capabilities if canonical(x) not in _NOT_SENSING]) == 1:
                    # one sensing capability with a name we do not know: the profile says what it senses
                    found = [sense for sense, mods in SENSE_MODIFIERS.items() if words & set(mods)]
                for sense in found:
                    s.capability.setdefault(sense, c)
                    mine.append(sense)
            s.of_robot[r.id] = tuple(dict.fromkeys(mine))
        return s

    @property
    def all(self) -> tuple[str, ...]:
        return tuple(self.capability)


def senses_of_capability(name: str) -> list[str]:
    c = canonical(name)
    if c == "inspect_thermal":
        return ["thermal"]
    if c == "inspect_visual":
        return ["visual"]
    parts = set(re.split(r"[_\-\s]+", name.lower()))
    return [sense for sense, mods in SENSE_MODIFIERS.items() if parts & set(mods)]


def sense_of_word(word: str) -> str | None:
    """The sense a modifier, noun or verb names (None: no sense of its own)."""
    for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS):
        for sense, words in table.items():
            if word in words:
                return sense
    return None


def modifier_words(text: str) -> list[str]:
    """The words of coordinated modifiers ("IR/RGB", "thermal and visual", "heat-sensing"), a
    hyphenated sense word kept whole ("eyes-on", "visible-light") and any other split at its hyphen."""
    out: list[str] = []
    for word in re.split(r"[\s,/&+]+", text):
        out.extend([word] if sense_of_word(word) is not None else word.split("-"))
    return [w for w in out if w]


def sense_of_instrument(word: str) -> str | None:
    """The sense a bare instrument noun names (None: it says no sense, like "sensor")."""
    return next((sense for sense, words in SENSE_INSTRUMENTS.items() if word in words), None)


def _words(text: str) -> set[str]:
    return set(re.findall(r"[a-z0-9]+(?:-[a-z]+)?", text.lower()))


ADVERB = {"thermal": "Thermally", "visual": "Visually"}


def op_kind(sense: str) -> str:
    """The operation kind of an inspection with this sense (assemble.KIND_SKILLS)."""
    return {"thermal": "inspect_thermal", "visual": "inspect_visual"}.get(sense, "inspect")
