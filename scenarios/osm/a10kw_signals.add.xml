<!-- Written by tools/game-signals from the net's own game programs: each green for 30 s in turn, with the shipped yellow and all-red phases between. -->
<additional>
    <tlLogic id="GS_cluster_1643085231_21432440_32500280_32500282" type="static" programID="teleopsim_fixed" offset="0">
        <phase duration="30" state="rrrrGGrrrrrrrGGGr" />
        <phase duration="4" state="rrrryyrrrrrrryyyr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrr" />
        <phase duration="30" state="rrrrrrGrrrrrrrrrG" />
        <phase duration="4" state="rrrrrryrrrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrr" />
        <phase duration="30" state="GGGGGrrrrrrrrrrrr" />
        <phase duration="4" state="yyyyyrrrrrrrrrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrr" />
        <phase duration="30" state="rrrrrrrrGGGGrGrrr" />
        <phase duration="4" state="rrrrrrrryyyyryrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="GS_cluster_21432412_32500298" type="static" programID="teleopsim_fixed" offset="0">
        <phase duration="30" state="GGGGGrrrr" />
        <phase duration="4" state="yyyyyrrrr" />
        <phase duration="2" state="rrrrrrrrr" />
        <phase duration="30" state="rrrrrGrrr" />
        <phase duration="4" state="rrrrryrrr" />
        <phase duration="2" state="rrrrrrrrr" />
        <phase duration="30" state="GrrrrrGGG" />
        <phase duration="4" state="yrrrrryyy" />
        <phase duration="2" state="rrrrrrrrr" />
    </tlLogic>
</additional>
