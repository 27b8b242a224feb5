#pragma once
// Semantic labels: free text, with a small vocabulary the later features know by name
// (vesselness shifts look up "blood"/"contrast", spatial conditions "air near blood", ...).
#include <string>
#include <vector>

namespace easel {

// air, lung, fat, soft-tissue, muscle, blood, contrast, vessel, bone, calcium, metal, skin,
// brain, csf, white-matter, grey-matter.
const std::vector<std::string>& labelVocabulary();
bool isVocabularyLabel(const std::string& label);
// Labels are matched case-insensitively with '_' and ' ' read as '-'; this is that canonical
// form ("Soft Tissue" -> "soft-tissue"). Free-text labels keep their words.
std::string canonicalLabel(const std::string& label);
// "" or " (did you mean 'soft-tissue'?)" for a near miss of the vocabulary, so a typo in a
// label a later feature looks up does not pass silently.
std::string labelSuggestion(const std::string& label);

}  // namespace easel
